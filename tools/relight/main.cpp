// relight: the field in a target light, I = sum_i k_i I_i (paper Eq. 4); or a point light turning about the
// vertical axis (Fig. 4), one numbered EXR per step.
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "field/field.hpp"
#include "light/interpolation.hpp"
#include "mesh/triangulation_io.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("relight", "Relight a reflectance field: weights (rf/weights/1) and images in, one EXR out.");
  std::string in, images = "images", out, out_dir, scheme_s = "solid-angle";
  std::vector<double> seq;
  bool half = false, quiet = false;
  tool.app.add_option("INPUT", in, "weights (rf/weights/1), or a triangulation (rf/tri/1) with --sequence-deg")
      ->required();
  tool.app.add_option("--images", images, "folder of the field's images, <id>.exr")->capture_default_str();
  tool.app.add_option("-o,--output", out, "relit image (OpenEXR)");
  tool.app
      .add_option("--sequence-deg", seq,
                  "THETA,PHI_FROM,PHI_TO,STEP: a point light turning about the vertical "
                  "axis; writes <out-dir>/frame_NNNN.exr")
      ->delimiter(',')
      ->expected(4);
  tool.app.add_option("--out-dir", out_dir, "folder for --sequence-deg frames");
  tool.app.add_option("--scheme", scheme_s, "interpolation for --sequence-deg: solid-angle or planar")
      ->check(CLI::IsMember({"solid-angle", "planar"}))
      ->capture_default_str();
  tool.app.add_flag("--half", half, "write half floats (default: float)");
  tool.app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  return tool.run(argc, argv, [&] {
    rf::set_exr_threads(0);  // the library reads files in parallel, each on one thread
    const int threads = rf::thread_count();
    const auto format = half ? rf::PixelFormat::half : rf::PixelFormat::float32;
    std::string kind;
    const rf::json doc = rf::read_manifest(in, {"weights", "tri"}, &kind);
    if (kind == "weights") {
      if (out.empty()) throw rf::UsageError("", "give -o for the relit image");
      std::vector<rf::WeightedImage> terms;
      std::set<int> seen;
      for (const auto& w : doc["weights"])
        if (!seen.insert(w["id"].get<int>()).second)
          throw rf::Error(
              in, "weights",
              "lists id " + std::to_string(w["id"].get<int>()) + " twice (weights writes one entry per id)");
      for (const auto& w : doc["weights"])
        terms.push_back({rf::image_path(images, w["id"].get<int>()), {w["k"][0], w["k"][1], w["k"][2]}});
      rf::Image img;
      {
        rf::Progress p(tool.name(), "images", terms.size(), quiet);
        img = rf::weighted_sum(terms, threads, [&](size_t done, size_t) { p.update(done); });
      }
      rf::check_finite(img, out);  // a weight that overflows the pixels (valid JSON, 1e308) is not an image
      rf::write_exr(out, img, format);
      return;
    }
    if (seq.size() != 4 || out_dir.empty())
      throw rf::UsageError("", "a triangulation needs --sequence-deg and --out-dir");
    if (!(seq[3] > 0)) throw rf::UsageError("--sequence-deg", "the step must be positive");
    if (!(seq[2] >= seq[1]))
      throw rf::UsageError("--sequence-deg", "PHI_TO is below PHI_FROM; give them in increasing order");
    const double count = std::floor((seq[2] - seq[1]) / seq[3] + 1e-9) + 1;
    if (!(count <= 100000))
      throw rf::UsageError("--sequence-deg", "makes " + (std::ostringstream() << count).str() +
                                                 " frames; at most 100000 (a larger STEP?)");
    const rf::Triangulation t = rf::read_tri(in);
    const rf::Locator loc(t);
    const rf::Scheme scheme = rf::parse_scheme(scheme_s);
    const int frames = static_cast<int>(count);
    rf::Progress progress(tool.name(), "frames", frames, quiet);
    for (int f = 0; f < frames; ++f) {
      const rf::Vec3 d = rf::dir_from_theta_phi(seq[0] * M_PI / 180, (seq[1] + f * seq[3]) * M_PI / 180);
      const rf::Lambda l = rf::lambda_at(loc, d, scheme);
      std::vector<rf::WeightedImage> terms;
      for (int c = 0; c < 3; ++c)
        if (l.v[c] >= 0) terms.push_back({rf::image_path(images, t.ids[l.v[c]]), {l.w[c], l.w[c], l.w[c]}});
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%04d.exr", f);
      const rf::Image frame = rf::weighted_sum(terms, threads);
      rf::check_finite(frame, out_dir + name);
      rf::write_exr(out_dir + name, frame, format);
      progress.update(f + 1);
    }
  });
}
