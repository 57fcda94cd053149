// rig-calibrate: the calibration of paper section 5.2.
//   shoot  each head aimed over DMX at pan and tilt in even steps, its spot photographed by the fish-eye camera at
//          the object (the virtual rig's, as the DMX side left it, or an exec camera)
//   fit    photographs -> calibration.json: each spot's direction and brightness factor
//   aim    a direction -> the preferred head, its pan and tilt, and the brightness factor (a check)
#include <chrono>
#include <cstdio>
#include <thread>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "cli/tool.hpp"
#include "capture/capture.hpp"
#include "calib/aim.hpp"
#include "calib/calibration.hpp"
#include "capture/shoot.hpp"
#include "sim/stage.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("rig-calibrate", "Calibrate the rig (section 5.2): fish-eye photographs of the spots -> calibration.json.");
  tool.app.require_subcommand(1);
  auto* shoot = tool.app.add_subcommand("shoot", "fish-eye photographs, one per head, pan and tilt, the heads aimed over DMX");
  auto* fit = tool.app.add_subcommand("fit", "photographs (rf/photos/1) -> calibration (rf/calibration/1)");
  auto* aim = tool.app.add_subcommand("aim", "the head, pan and tilt the calibration gives for a direction");
  std::string out_dir, photos, out = "-", cal, rig_path = "rig.json", state_path = "rig-state.json", dmx = "sim",
              camera = "sim", lock_path = "rig.lock";
  double keep_alive_s = 1;
  double step = 10, threshold = 0.05, theta_deg = 0, phi_deg = 0;
  std::vector<double> pan{0, 350}, tilt{135, 265};
  int size = 192;
  shoot->add_option("--step-deg", step, "pan and tilt step")->check(rf::positive())->capture_default_str();
  shoot->add_option("--pan-deg", pan, "FROM,TO")->delimiter(',')->expected(2)->capture_default_str();
  shoot->add_option("--tilt-deg", tilt, "FROM,TO (half the tilt range points straight up)")->delimiter(',')->expected(2)
      ->capture_default_str();
  shoot->add_option("--size", size, "fish-eye image size in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  shoot->add_option("--out-dir", out_dir, "folder for the photographs and photos.json")->required();
  shoot->add_option("--rig", rig_path, "the heads (rf/rig/1)")->capture_default_str();
  shoot->add_option("--state", state_path, "the rig's last state, read and rewritten (rf/rig-state/1)")->capture_default_str();
  shoot->add_option("--dmx", dmx, "sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]")
      ->capture_default_str();
  shoot->add_option("--keep-alive-s", keep_alive_s, "sacn / artnet: resend the frame this often (0: never)")
      ->check(rf::non_negative())->capture_default_str();
  shoot->add_option("--camera", camera, "sim (the virtual rig's fish-eye, as DMX left the heads) or exec:CMD (CMD writes "
                    "the linear OpenEXR photograph $RF_OUT, of $RF_SIZE pixels square, for $RF_HEAD at $RF_PAN_DEG, "
                    "$RF_TILT_DEG)")->capture_default_str();
  shoot->add_option("--lock", lock_path, "the rig's lock, held while shooting")->capture_default_str();
  fit->add_option("PHOTOS", photos, "photos.json (rf/photos/1)")->required();
  fit->add_option("--threshold", threshold, "pixels above this fraction of the brightest belong to the spot")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  fit->add_option("-o,--output", out, "calibration (rf/calibration/1), - for stdout")->capture_default_str();
  aim->add_option("CALIBRATION", cal, "calibration.json")->required();
  aim->add_option("--theta-deg", theta_deg, "direction: angle from the zenith")->required();
  aim->add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (*shoot) {
      if (camera != "sim" && camera.rfind("exec:", 0) != 0)
        throw rf::UsageError("--camera", "is \"" + camera + "\"; expected sim or exec:CMD");
      const rf::DmxTarget target = rf::parse_dmx_target(dmx);
      const rf::RigLock lock(lock_path, tool.name());
      const rf::Rig rig = rf::read_rig(rig_path);
      rf::RigState state = rf::read_rig_state(state_path, rig);
      std::filesystem::create_directories(out_dir);
      rf::DmxLink link(target, static_cast<uint8_t>(state.sequence), keep_alive_s);
      bool first = true;
      rf::json list = rf::json::array();
      for (size_t h = 0; h < rig.heads.size(); ++h)
        for (double p = pan[0]; p <= pan[1] + 1e-9; p += step)
          for (double t = tilt[0]; t <= tilt[1] + 1e-9; t += step) {
            char name[96];
            std::snprintf(name, sizeof name, "/h%zu-p%03.0f-t%03.0f.exr", h, p, t);
            const std::string file = out_dir + name;
            // the head where its channels put it (16-bit steps), as the photograph records it
            rf::RigState aimed = state;
            double settle = rf::aim_head_at(rig, aimed, static_cast<int>(h), p, t, "narrow");
            if (!rf::keep_existing_image(tool.name(), file, size, size)) {
              state = aimed;
              link.send(state.universe);
              state.sequence = link.sequence();
              rf::write_rig_state(state_path, rig, state);
              if (first && link.may_have_lapsed()) settle = std::max(settle, rf::worst_travel_s(rig));
              first = false;
              if (target.kind != rf::DmxTarget::sim) std::this_thread::sleep_for(std::chrono::duration<double>(settle));
              if (camera == "sim") {
                rf::write_exr(file, rf::fisheye_as_left(rig_path, state_path, size), rf::PixelFormat::half);
              } else {
                const std::string tmp = file + ".exec.exr";
                rf::run_exec_camera(camera.substr(5), {{"RF_HEAD", rig.heads[h].name},
                                                       {"RF_PAN_DEG", std::to_string(state.heads[h].pan_deg)},
                                                       {"RF_TILT_DEG", std::to_string(state.heads[h].tilt_deg)},
                                                       {"RF_SIZE", std::to_string(size)}},
                                    tmp, "for " + rig.heads[h].name + " at pan " + std::to_string(p) + ", tilt " + std::to_string(t));
                rf::Image img = rf::read_exr(tmp);
                std::remove(tmp.c_str());
                if (img.width != size || img.height != size)
                  throw rf::Error(camera.substr(5), "", "photographed " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                                            ", not the --size " + std::to_string(size) + " square asked for");
                rf::write_exr(file, img, rf::PixelFormat::half);
              }
              link.check();
            }
            list.push_back({{"head", h}, {"pan_deg", aimed.heads[h].pan_deg}, {"tilt_deg", aimed.heads[h].tilt_deg}, {"file", file}});
          }
      rf::json heads = rf::json::array();
      for (const auto& h : rig.heads) heads.push_back(h.name);
      rf::json doc{{"schema", "rf/photos/1"}, {"camera", camera == "sim" ? "sim:fisheye" : camera}, {"projection", "fisheye"},
                   {"heads", heads}, {"lens_radius_px", rf::kFisheyeRadiusFraction * size}, {"step_deg", step},
                   {"dmx", dmx}, {"photos", list}};
      doc["producer"] = rf::producer(tool.name(), tool.args(), {rig_path});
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
