// scheme-fit: beyond the paper, an interpolation fitted to a sparse capture. Chooses the width and ridge of an
// interpolating Gaussian RBF (weights summing to one) by leave-one-out on the field's own images, and reports its
// error by a nested leave-one-out (each light's parameters chosen without it) beside the barycentric scheme's.
#include <cmath>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "light/rbf.hpp"
#include "mesh/triangulation_io.hpp"
#include "refine/leave_one_out.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("scheme-fit",
                "Fit an interpolating Gaussian RBF to a capture by leave-one-out; report its nested "
                "leave-one-out error beside barycentric interpolation's.");
  std::string tri_path, images = "images", out = "-";
  int box = 1, max_directions = 400;
  tool.app.add_option("TRI", tri_path, "triangulation of the field (rf/tri/1)")->required();
  tool.app.add_option("--images", images, "folder of the field's images, <id>.exr")->capture_default_str();
  tool.app.add_option("--box", box, "average k x k boxes first")->capture_default_str()->check(CLI::Range(1, 64));
  tool.app
      .add_option("--max-directions", max_directions, "refuse larger fields (the nested leave-one-out grows as n^4)")
      ->capture_default_str()
      ->check(CLI::Range(3, 5000));
  tool.app.add_option("-o,--output", out, "the fitted scheme (rf/scheme/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    const rf::Triangulation t = rf::read_tri(tri_path);
    const int n = static_cast<int>(t.ids.size());
    if (n > max_directions)
      throw rf::Error(tri_path, "",
                      std::to_string(n) + " directions: the RBF is for sparse captures (at most " +
                          std::to_string(max_directions) + ", --max-directions); keep barycentric interpolation");
    // the images' inner products, each image read once
    rf::Image like = rf::read_field_image(rf::image_path(images, t.ids[0]));
    like.rgb.clear();
    std::vector<rf::Image> field(n);
    for (int i = 0; i < n; ++i) {
      const std::string path = rf::image_path(images, t.ids[i]);
      field[i] = rf::crop_and_box(rf::read_field_image(path, &like), {}, box, path);
    }
    Eigen::MatrixXd gram(n, n);
#pragma omp parallel for schedule(dynamic)
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) {
        double s = 0;
        for (size_t k = 0; k < field[a].rgb.size(); ++k) s += static_cast<double>(field[a].rgb[k]) * field[b].rgb[k];
        gram(a, b) = gram(b, a) = s;
      }
    const double energy = gram.trace();
    if (!(energy > 0)) throw rf::Error(images, "", "every image of the field is black: nothing to fit");
    const rf::RbfFit fit = rf::with_file(tri_path, [&] { return rf::fit_rbf(t.dirs, gram); });
    const Eigen::VectorXd nested = rf::with_file(tri_path, [&] { return rf::nested_loo_errors(t.dirs, gram); });
    const Eigen::VectorXd chosen = rf::RbfModel(t.dirs, fit.best).loo_errors(gram);
    rf::json per = rf::json::array();
    double bary = 0;
    for (int i = 0; i < n; ++i) {
      const double b = rf::leave_one_out_error(rf::leave_one_out_lambda(t, i, rf::Scheme::solid_angle), i,
                                               [&](int x, int y) { return gram(x, y); });
      bary += b;
      per.push_back({{"id", t.ids[i]}, {"barycentric", b}, {"rbf", chosen(i)}, {"rbf_nested", nested(i)}});
    }
    rf::json ids = rf::json::array();
    for (int id : t.ids) ids.push_back(id);
    rf::json doc{
        {"schema", rf::schema_id("scheme")},
        {"scheme", "rbf"},
        {"kernel", "gaussian"},
        {"width_rad", fit.best.width_rad},
        {"ridge", fit.best.ridge},
        {"degree", fit.best.degree},
        {"triangulation", tri_path},
        {"images", images},
        {"box", box},
        {"ids", ids},
        {"tried", fit.tried},
        {"loo", {{"barycentric", bary / energy}, {"rbf", fit.loo_relative}, {"rbf_nested", nested.sum() / energy}}},
        {"per_direction", per}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {tri_path});
    rf::write_manifest(out, doc, "scheme");
  });
}
