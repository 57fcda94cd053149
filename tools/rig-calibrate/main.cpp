// rig-calibrate: the calibration of paper section 5.2.
//   shoot  the virtual rig's fish-eye camera photographs each head's spot, pan and tilt in even steps
//   fit    photographs -> calibration.json: each spot's direction and brightness factor
//   aim    a direction -> the preferred head, its pan and tilt, and the brightness factor (a check)
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/tool.hpp"
#include "rig/calibration.hpp"
#include "rig/stage.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("rig-calibrate", "Calibrate the rig (section 5.2): fish-eye photographs of the spots -> calibration.json.");
  tool.app.require_subcommand(1);
  auto* shoot = tool.app.add_subcommand("shoot", "the virtual rig's fish-eye photographs, one per head, pan and tilt");
  auto* fit = tool.app.add_subcommand("fit", "photographs (rf/photos/1) -> calibration (rf/calibration/1)");
  auto* aim = tool.app.add_subcommand("aim", "the head, pan and tilt the calibration gives for a direction");
  std::string out_dir, photos, out = "-", cal;
  double step = 10, threshold = 0.05, theta_deg = 0, phi_deg = 0;
  std::vector<double> pan{0, 350}, tilt{135, 265};
  int size = 192;
  shoot->add_option("--step-deg", step, "pan and tilt step")->check(rf::positive())->capture_default_str();
  shoot->add_option("--pan-deg", pan, "FROM,TO")->delimiter(',')->expected(2)->capture_default_str();
  shoot->add_option("--tilt-deg", tilt, "FROM,TO (half the tilt range points straight up)")->delimiter(',')->expected(2)
      ->capture_default_str();
  shoot->add_option("--size", size, "fish-eye image size in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  shoot->add_option("--out-dir", out_dir, "folder for the photographs and photos.json")->required();
  fit->add_option("PHOTOS", photos, "photos.json (rf/photos/1)")->required();
  fit->add_option("--threshold", threshold, "pixels above this fraction of the brightest belong to the spot")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  fit->add_option("-o,--output", out, "calibration (rf/calibration/1), - for stdout")->capture_default_str();
  aim->add_option("CALIBRATION", cal, "calibration.json")->required();
  aim->add_option("--theta-deg", theta_deg, "direction: angle from the zenith")->required();
  aim->add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (*shoot) {
      const rf::Stage st = rf::hidden_stage();
      std::filesystem::create_directories(out_dir);
      rf::json list = rf::json::array();
      for (size_t h = 0; h < st.heads.size(); ++h)
        for (double p = pan[0]; p <= pan[1] + 1e-9; p += step)
          for (double t = tilt[0]; t <= tilt[1] + 1e-9; t += step) {
            char name[96];
            std::snprintf(name, sizeof name, "/h%zu-p%03.0f-t%03.0f.exr", h, p, t);
            const std::string file = out_dir + name;
            if (!rf::keep_existing_image(tool.name(), file, size, size)) rf::write_exr(file, rf::fisheye_photo(st, static_cast<int>(h), p, t, size), rf::PixelFormat::half);
            list.push_back({{"head", h}, {"pan_deg", p}, {"tilt_deg", t}, {"file", file}});
          }
      rf::json heads = rf::json::array();
      for (const auto& h : st.heads) heads.push_back(h.name);
      rf::json doc{{"schema", "rf/photos/1"}, {"camera", "sim:fisheye"}, {"projection", "fisheye"}, {"heads", heads},
                   {"lens_radius_px", rf::kFisheyeRadiusFraction * size},
                   {"step_deg", step}, {"photos", list}};
      doc["producer"] = rf::producer(tool.name(), tool.args(), {});
      rf::write_manifest(out_dir + "/photos.json", doc, "photos");
    } else if (*fit) {
      const rf::json doc = rf::read_manifest(photos, "photos");
      rf::RigCalibration c;
      c.heads = doc["heads"].get<std::vector<std::string>>();
      c.step_deg = doc["step_deg"];
      for (const auto& p : doc["photos"]) {
        const std::string file = p["file"];
        const rf::Image img = rf::read_exr(file);
        rf::check_finite(img, file);
        if (img.width != img.height) throw rf::Error(file, "", "a fish-eye photograph must be square (the lens circle fills it)");
        rf::CalSample s = rf::measure_photo(img, threshold, doc.value("lens_radius_px", img.width / 2.0));
        s.head = p["head"], s.pan_deg = p["pan_deg"], s.tilt_deg = p["tilt_deg"];
        c.samples.push_back(s);
      }
      rf::json out_doc = rf::calibration_to_json(c);
      out_doc["threshold"] = threshold;
      out_doc["producer"] = rf::producer(tool.name(), tool.args(), {photos});
      rf::write_manifest(out, out_doc, "calibration");
    } else {
      const rf::RigCalibration c = rf::read_calibration(cal);
      const rf::Aim a = rf::aim_for(c, rf::dir_from_theta_phi(theta_deg * M_PI / 180, phi_deg * M_PI / 180));
      if (a.head < 0) throw rf::Error(cal, "", "no head reaches theta " + std::to_string(theta_deg) + ", phi " + std::to_string(phi_deg));
      std::printf("{\"head\": \"%s\", \"pan_deg\": %.6f, \"tilt_deg\": %.6f, \"brightness\": %.9g}\n",
                  c.heads[a.head].c_str(), a.pan_deg, a.tilt_deg, a.brightness);
    }
  });
}
