// rig-calibrate: the calibration of paper section 5.2.
//   shoot  each head aimed over DMX at pan and tilt in even steps, its spot photographed by the fish-eye camera at
//          the object (the virtual rig's, as the DMX side left it, an exec camera, or a bracket through libgphoto2)
//   fit    photographs -> calibration.json: each spot's direction and brightness factor
//   aim    a direction -> the preferred head, its pan and tilt, and the brightness factor (a check)
#include "calib/aim.hpp"
#include "calib/calibration.hpp"
#include "capture/fisheye.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "sim/stage.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("rig-calibrate",
                "Calibrate the rig (section 5.2): fish-eye photographs of the spots -> calibration.json.");
  tool.app.require_subcommand(1);
  auto* shoot =
      tool.app.add_subcommand("shoot", "fish-eye photographs, one per head, pan and tilt, the heads aimed over DMX");
  auto* fit = tool.app.add_subcommand("fit", "photographs (rf/photos/1) -> calibration (rf/calibration/1)");
  auto* aim = tool.app.add_subcommand("aim", "the head, pan and tilt the calibration gives for a direction");
  rf::FisheyeRequest req;
  req.lens_radius = rf::kFisheyeRadiusFraction;
  std::string photos, out = "-", cal;
  double threshold = 0.05, theta_deg = 0, phi_deg = 0, min_exposure_ms = 0.25;
  std::vector<double> pan{0, 350}, tilt{135, 265}, exposures_ms;
  shoot->add_option("--step-deg", req.step_deg, "pan and tilt step")->check(rf::positive())->capture_default_str();
  shoot->add_option("--pan-deg", pan, "FROM,TO")->delimiter(',')->expected(2)->capture_default_str();
  shoot->add_option("--tilt-deg", tilt, "FROM,TO (half the tilt range points straight up)")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  shoot->add_option("--size", req.size, "sim and exec: the photograph's size in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  shoot
      ->add_option("--lens-radius", req.lens_radius,
                   "pixels from the photograph's centre to 90 degrees, as a fraction "
                   "of its side")
      ->check(CLI::Range(0.05, 0.5))
      ->capture_default_str();
  shoot->add_option("--out-dir", req.out_dir, "folder for the photographs, their brackets and photos.json")->required();
  shoot->add_option("--rig", req.rig, "the heads (rf/rig/1)")->capture_default_str();
  shoot->add_option("--state", req.state, "the rig's last state, read and rewritten (rf/rig-state/1)")
      ->capture_default_str();
  shoot
      ->add_option("--dmx", req.dmx,
                   "sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]")
      ->capture_default_str();
  shoot->add_option("--keep-alive-s", req.keep_alive_s, "sacn / artnet: resend the frame this often (0: never)")
      ->check(rf::non_negative())
      ->capture_default_str();
  shoot
      ->add_option(
          "--camera", req.camera,
          "sim (the virtual rig's fish-eye, as DMX left the heads), exec:CMD (CMD writes "
          "the photograph $RF_OUT, of $RF_SIZE pixels square, for $RF_HEAD at $RF_PAN_DEG, $RF_TILT_DEG: a linear "
          "OpenEXR, or with --exposures-ms an 8-bit PNG for $RF_EXPOSURE_S, frame $RF_FRAME) or "
          "gphoto2[:MODEL@PORT] (a bracket through libgphoto2)")
      ->capture_default_str();
  shoot
      ->add_option("--exposures-ms", exposures_ms,
                   "a bracket per photograph (exec, gphoto2), merged with --response; a "
                   "frame not square is cut to the square at its centre")
      ->delimiter(',')
      ->check(rf::positive());
  shoot
      ->add_option("--min-exposure-ms", min_exposure_ms,
                   "while a bracket's shortest frame still saturates, add one a "
                   "quarter as long, down to this")
      ->check(rf::positive())
      ->capture_default_str();
  shoot->add_option("--response", req.response,
                    "the fish-eye camera's response (rf/response/1) the brackets are merged "
                    "with; without it only the brackets are taken (recover it from them: hdr-merge --calibrate)");
  shoot->add_option("--lock", req.lock, "the rig's lock, held while shooting")->capture_default_str();
  fit->add_option("PHOTOS", photos, "photos.json (rf/photos/1)")->required();
  fit->add_option("--threshold", threshold, "pixels above this fraction of the brightest belong to the spot")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  fit->add_option("-o,--output", out, "calibration (rf/calibration/1), - for stdout")->capture_default_str();
  aim->add_option("CALIBRATION", cal, "calibration.json")->required();
  aim->add_option("--theta-deg", theta_deg, "direction: angle from the zenith")->required();
  aim->add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (*shoot) {
      req.pan_from_deg = pan[0], req.pan_to_deg = pan[1], req.tilt_from_deg = tilt[0], req.tilt_to_deg = tilt[1];
      for (double ms : exposures_ms) req.exposures_s.push_back(ms / 1000);
      req.min_exposure_s = min_exposure_ms / 1000;
      rf::shoot_fisheye(req, tool.name(), tool.args());
    } else if (*fit) {
      const rf::json doc = rf::read_manifest(photos, "photos");
      rf::RigCalibration c;
      c.heads = doc["heads"].get<std::vector<std::string>>();
      c.step_deg = doc["step_deg"];
      for (const auto& p : doc["photos"]) {
        const std::string file = p["file"];
        const rf::Image img = rf::read_exr(file);
        rf::check_finite(img, file);
        if (img.width != img.height)
          throw rf::Error(file, "", "a fish-eye photograph must be square (the lens circle fills it)");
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
      if (a.head < 0)
        throw rf::Error(cal, "",
                        "no head reaches theta " + std::to_string(theta_deg) + ", phi " + std::to_string(phi_deg));
      rf::write_text(
          "-",
          rf::json{
              {"head", c.heads[a.head]}, {"pan_deg", a.pan_deg}, {"tilt_deg", a.tilt_deg}, {"brightness", a.brightness}}
                  .dump() +
              "\n");
    }
  });
}
