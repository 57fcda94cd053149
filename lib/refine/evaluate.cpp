#include "refine/evaluate.hpp"

#include "core/threads.hpp"
#include "image/exr.hpp"
#include "mesh/locate.hpp"
#include "refine/leave_one_out.hpp"

namespace rf {

namespace {

Image prepared(const std::string& path, const Image* like, const EvalOptions& opt) {
  return crop_and_box(read_field_image(path, like), opt.roi, opt.box, path);
}

// The field's images as compared, and the first's size and kernel (`like`) that every image is checked against.
std::vector<Image> read_field(const Triangulation& t, const EvalOptions& opt, Image* like) {
  *like = read_exr_header(image_path(opt.images, t.ids[0]));
  std::vector<Image> field(t.ids.size());
  for (size_t i = 0; i < t.ids.size(); ++i) field[i] = prepared(image_path(opt.images, t.ids[i]), like, opt);
  return field;
}

}  // namespace

FieldErrors field_errors(const Triangulation& t, const DirectionSet& refs, const std::string& ref_images,
                         const EvalOptions& opt) {
  Image like;
  const std::vector<Image> field = read_field(t, opt, &like);
  const Locator loc(t);
  if (opt.any_kernel) like.attrs.erase("kernel");
  const size_t n = refs.ids.size();
  FieldErrors e{std::vector<double>(n), std::vector<double>(n), field[0].width, field[0].height};
  in_batches(
      n, thread_count(),
      [&](size_t r) {
        const Image ref = prepared(image_path(ref_images, refs.ids[r]), &like, opt);
        if (opt.rbf) {
          const Eigen::VectorXd w = opt.rbf->weights_at(refs.dirs[r]);
          e.sse[r] = sse(predict(std::vector<double>(w.data(), w.data() + w.size()), field), ref);
        } else {
          e.sse[r] = sse(predict(lambda_at(loc, refs.dirs[r], opt.scheme), field), ref);
        }
        e.ref_ss[r] = sum_squares(ref);
      },
      [&](size_t, size_t end) {
        if (opt.progress) opt.progress(end);
      });
  return e;
}

FieldErrors field_errors_loo(const Triangulation& t, const EvalOptions& opt) {
  Image like;
  const std::vector<Image> field = read_field(t, opt, &like);
  const size_t n = t.ids.size();
  FieldErrors e{std::vector<double>(n), std::vector<double>(n), field[0].width, field[0].height};
#pragma omp parallel for schedule(dynamic) num_threads(thread_count())
  for (long i = 0; i < static_cast<long>(n); ++i) {
    e.sse[i] = sse(predict(leave_one_out_lambda(t, static_cast<int>(i), opt.scheme), field), field[i]);
    e.ref_ss[i] = sum_squares(field[i]);
  }
  if (opt.progress) opt.progress(n);
  return e;
}

}  // namespace rf
