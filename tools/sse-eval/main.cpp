// sse-eval: the error of a reflectance field against a dense reference set (paper section 8.3.1, Figs. 6-7), or of
// one rendering against another in the same light; --loo: of each of a field's images predicted from the others.

#include <cstdio>
#include <optional>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "field/field.hpp"
#include "image/exr.hpp"
#include "light/interpolation.hpp"
#include "light/rbf.hpp"
#include "mesh/triangulation_io.hpp"
#include "refine/evaluate.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("sse-eval",
                "Squared error of a field against reference images (per direction and in total), or of "
                "a rendering against a reference rendering.");
  std::string tri_path, images = "images", ref_set, ref_images, render, against, out = "-", scheme_s = "solid-angle";
  std::vector<int> roi_v;
  int box = 1;
  bool quiet = false, any_kernel = false, loo = false;
  tool.app.add_option("TRI", tri_path, "triangulation of the field (rf/tri/1)");
  tool.app.add_option("--images", images, "folder of the field's images, <id>.exr")->capture_default_str();
  tool.app.add_option("--reference", ref_set, "reference directions (rf/set/1)");
  tool.app.add_option("--reference-images", ref_images,
                      "folder of the reference images (default: beside the set, images/)");
  tool.app.add_option("--render", render, "compare this rendering ...");
  tool.app.add_option("--against", against, "... against this reference rendering");
  tool.app.add_option("--roi", roi_v, "X,Y,W,H region compared (default: all)")->delimiter(',')->expected(4);
  tool.app.add_option("--box", box, "average k x k boxes before comparing (the paper used 3 or 4)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  tool.app.add_option("--scheme", scheme_s, "interpolation: solid-angle or planar")
      ->check(CLI::IsMember({"solid-angle", "planar"}))
      ->capture_default_str();
  std::string rbf_path;
  tool.app.add_option("--rbf", rbf_path,
                      "predict with the RBF scheme-fit fitted to this field (rf/scheme/1) in place "
                      "of --scheme (not with --loo: scheme-fit reports the RBF's nested leave-one-out)");
  tool.app.add_option("-o,--output", out, "evaluation (rf/eval/1), - for stdout")->capture_default_str();
  tool.app.add_flag("--any-kernel", any_kernel,
                    "references may be taken with another kernel than the field (a "
                    "two-level field against a narrow reference)");
  tool.app.add_flag("--loo", loo,
                    "leave-one-out: each of the field's own images against its prediction from the "
                    "others (a capture with no held-out reference)");
  tool.app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  return tool.run(argc, argv, [&] {
    rf::Roi roi;
    if (roi_v.size() == 4) roi = {roi_v[0], roi_v[1], roi_v[2], roi_v[3]};
    rf::json doc{{"schema", rf::schema_id("eval")}, {"box", box}};
    auto prep = [&](const std::string& path, const rf::Image* like) {
      return rf::crop_and_box(rf::read_field_image(path, like), roi, box, path);
    };
    auto finish = [&](double total, double ref_ss, long pixels) {
      doc["total_sse"] = total;
      doc["relative_sse"] = ref_ss > 0 ? rf::json(total / ref_ss) : rf::json(nullptr);
      doc["pixels"] = pixels;
      doc["roi"] = roi.w ? std::vector<int>{roi.x, roi.y, roi.w, roi.h} : std::vector<int>{0, 0, 0, 0};
      if (ref_ss == 0) std::fprintf(stderr, "sse-eval: the references are all black: relative error undefined\n");
    };
    if (!render.empty() || !against.empty()) {
      if (render.empty() || against.empty()) throw rf::UsageError("", "--render and --against go together");
      const rf::Image b = prep(against, nullptr), a = rf::crop_and_box(rf::read_field_image(render), roi, box, render);
      if (a.width != b.width || a.height != b.height) throw rf::Error(render, "", "differs in size from " + against);
      doc["mode"] = "images";
      finish(rf::sse(a, b), rf::sum_squares(b), static_cast<long>(a.width) * a.height);
      doc["producer"] = rf::producer(tool.name(), tool.args(), {render, against});
      rf::write_manifest(out, doc, "eval");
      return;
    }
    if (loo && (tri_path.empty() || !ref_set.empty()))
      throw rf::UsageError("--loo", "needs TRI and no --reference: the field is its own reference");
    if (!loo && (tri_path.empty() || ref_set.empty()))
      throw rf::UsageError("", "give TRI and --reference (or --render and --against)");
    if (!loo && ref_images.empty()) {
      const auto slash = ref_set.find_last_of('/');
      ref_images = (slash == std::string::npos ? std::string(".") : ref_set.substr(0, slash)) + "/images";
    }
    if (loo && !rbf_path.empty())
      throw rf::UsageError("--rbf",
                           "not with --loo: scheme-fit reports the RBF's leave-one-out error, nested so that no "
                           "image takes part in choosing the parameters that predict it");
    const rf::Triangulation t = rf::read_tri(tri_path);
    const rf::Scheme scheme = rf::parse_scheme(scheme_s);
    std::optional<rf::RbfModel> rbf;
    if (!rbf_path.empty()) {
      rbf.emplace(rf::read_rbf(rbf_path, t));
      scheme_s = "rbf";
      doc["rbf"] = rf::rbf_record(rbf_path, *rbf);
    }
    rf::DirectionSet refs;
    if (!loo) refs = rf::read_set(ref_set);
    if (!loo && refs.ids.empty())
      throw rf::Error(ref_set, "directions", "is empty: no reference to measure the field against");
    // what is measured: each reference direction, or (--loo) each of the field's own
    const std::vector<int>& ids = loo ? t.ids : refs.ids;
    const std::vector<rf::Vec3>& dirs = loo ? t.dirs : refs.dirs;
    const size_t n = ids.size();
    rf::Progress progress(tool.name(), loo ? "directions" : "references", n, quiet);
    rf::EvalOptions opt;
    opt.images = images, opt.roi = roi, opt.box = box, opt.scheme = scheme, opt.any_kernel = any_kernel;
    opt.rbf = rbf ? &*rbf : nullptr;
    opt.progress = [&](size_t done) { progress.update(done); };
    rf::set_exr_threads(0);  // the library reads files in parallel, each on one thread
    const rf::FieldErrors fe = loo ? rf::field_errors_loo(t, opt) : rf::field_errors(t, refs, ref_images, opt);
    const std::vector<double>&errs = fe.sse, &ref_ss = fe.ref_ss;
    rf::json per = rf::json::array();
    double total = 0, ss = 0, mx = 0;
    for (size_t r = 0; r < n; ++r) {
      per.push_back(
          {{"id", ids[r]}, {"theta_rad", rf::theta_of(dirs[r])}, {"phi_rad", rf::phi_of(dirs[r])}, {"sse", errs[r]}});
      if (loo) per.back()["relative_sse"] = ref_ss[r] > 0 ? rf::json(errs[r] / ref_ss[r]) : rf::json(nullptr);
      total += errs[r], ss += ref_ss[r], mx = std::max(mx, errs[r]);
    }
    doc["mode"] = loo ? "loo" : "field";
    doc["triangulation"] = tri_path;
    doc["scheme"] = scheme_s;
    doc["per_direction"] = per;
    doc["max_sse"] = mx;
    doc["references"] = n;
    if (loo) {
      finish(total, ss, static_cast<long>(fe.width) * fe.height);
      doc["producer"] = rf::producer(tool.name(), tool.args(), {tri_path});
      rf::write_manifest(out, doc, "eval");
      return;
    }
    doc["reference"] = ref_set;
    // A reference image taken in one of the field's own directions is no held-out test of the interpolation.
    double closest = M_PI;
    for (const rf::Vec3& r : refs.dirs)
      for (const rf::Vec3& d : t.dirs) closest = std::min(closest, rf::angle_between(r, d));
    doc["closest_reference_deg"] = closest * 180 / M_PI;
    if (closest < 1e-6)
      std::fprintf(stderr, "sse-eval: %s: a reference direction is one of the field's own: its error is not held out\n",
                   ref_set.c_str());
    finish(total, ss, static_cast<long>(fe.width) * fe.height);
    doc["producer"] = rf::producer(tool.name(), tool.args(),
                                   rbf_path.empty() ? std::vector<std::string>{tri_path, ref_set}
                                                    : std::vector<std::string>{tri_path, ref_set, rbf_path});
    rf::write_manifest(out, doc, "eval");
  });
}
