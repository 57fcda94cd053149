// kernel-spectrum: the power spectrum of a light along phi, its 10% / 50% frequencies and the largest spacing of
// directions each allows (paper section 10.1, Fig. 14); from a kernel profile or a photograph of the light.
#include <cmath>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "light/spectrum.hpp"
#include "light/target.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("kernel-spectrum", "Power spectrum of a light's intensity along phi, with v10%/v50% and d10%/d50%.");
  std::string kernel, image, proj_s = "latlong", out = "-";
  double theta_deg = 90, threshold = 0.05, radius = -1;
  int samples = 1440, keep = 360;
  auto* g_k = tool.app.add_option("--kernel", kernel, "narrow, wide, or a kernel file (rf/kernel/1)");
  auto* g_i = tool.app.add_option("--image", image,
                                  "a photographed light: environment map or calibration "
                                  "fish-eye image (OpenEXR)");
  g_k->excludes(g_i);
  tool.app.add_option("--projection", proj_s, "--image projection: latlong, angular, fisheye")
      ->check(CLI::IsMember({"latlong", "angular", "fisheye"}))
      ->capture_default_str();
  tool.app
      .add_option("--theta-deg", theta_deg,
                  "--kernel: the polar angle of the light's centre (90: the horizon, "
                  "where phi is arc length)")
      ->check(CLI::Range(1.0, 179.0))
      ->capture_default_str();
  tool.app
      .add_option("--fisheye-radius", radius,
                  "--image fisheye: pixels from the centre to 90 degrees (default: half "
                  "the shorter side; rig-calibrate's photographs: 0.4 x their size)")
      ->check(rf::positive());
  tool.app
      .add_option("--threshold", threshold,
                  "--image: texels above this fraction of the brightest find the "
                  "centre")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  tool.app.add_option("--samples", samples, "azimuths sampled (the paper: 1440)")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  tool.app.add_option("--keep", keep, "frequencies written to the manifest")
      ->check(CLI::Range(1, 1 << 19))
      ->capture_default_str();
  tool.app.add_option("-o,--output", out, "spectrum (rf/spectrum/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (kernel.empty() == image.empty()) throw rf::UsageError("", "give --kernel or --image");
    rf::json doc{{"schema", "rf/spectrum/1"}, {"samples", samples}};
    rf::Spectrum s;
    if (!kernel.empty()) {
      const rf::Kernel k = rf::load_kernel(kernel);
      s = rf::spectrum_of(rf::kernel_profile(k, theta_deg * M_PI / 180, samples));
      doc["source"] = {{"kernel", k.name}, {"theta_rad", theta_deg * M_PI / 180}};
    } else {
      rf::MapLight how;
      how.projection = rf::parse_projection(proj_s);
      how.lens.radius = radius;
      const rf::Image map = rf::read_exr(image);
      rf::check_finite(map, image);
      const rf::MapProfile m = rf::with_file(image, [&] { return rf::map_profile(map, how, samples, threshold); });
      s = rf::with_file(image, [&] { return rf::spectrum_of(m.profile); });
      doc["source"] = {{"image", image},
                       {"projection", proj_s},
                       {"theta_rad", m.theta_rad},
                       {"phi_rad", m.phi_rad},
                       {"empty_bins", m.empty_bins}};
    }
    doc["v10"] = s.v10, doc["d10_deg"] = s.d10_deg, doc["v50"] = s.v50, doc["d50_deg"] = s.d50_deg;
    doc["power"] = std::vector<double>(s.power.begin(), s.power.begin() + std::min<size_t>(keep + 1, s.power.size()));
    doc["producer"] = rf::producer(tool.name(), tool.args(),
                                   image.empty() ? std::vector<std::string>{} : std::vector<std::string>{image});
    rf::write_manifest(out, doc, "spectrum");
  });
}
