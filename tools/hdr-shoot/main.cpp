// hdr-shoot: one bracket of exposures for the light the rig has set (paper section 5.1): the frames, then
// bracket.json (rf/bracket/1), written last.
#include <cstdio>
#include <filesystem>

#include "capture/shoot.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "device/gphoto.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("hdr-shoot", "Take an exposure bracket for one light direction: sim, replay, exec or gphoto2 camera.");
  std::string camera = "sim", set_path, out_dir, out, list, download;
  rf::ShotRequest req;
  double theta_deg = -1, phi_deg = 0;
  int id = -1;
  std::vector<double> exposures_ms{20, 80, 200, 1000};
  double min_exposure_ms = 0.25;
  tool.app
      .add_option("--camera", camera,
                  "sim[:SCENE], replay:PATH (a dense set or .lp), exec:CMD, or "
                  "gphoto2[:MODEL@PORT]")
      ->capture_default_str();
  tool.app.add_option("--set", set_path, "the direction comes from this set (rf/set/1) ...");
  tool.app.add_option("--id", id, "... with this id");
  tool.app.add_option("--theta-deg", theta_deg, "or the direction: angle from the zenith");
  tool.app.add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  tool.app.add_option("--kernel", req.kernel, "the light's kernel (sim: narrow, wide or a kernel file)")
      ->capture_default_str();
  tool.app
      .add_option("--exposures-ms", exposures_ms,
                  "exposure times (multiples of 20 ms cancel 50 Hz flicker; "
                  "unequal steps pin the response down)")
      ->delimiter(',')
      ->capture_default_str();
  tool.app
      .add_option("--min-exposure-ms", min_exposure_ms,
                  "while the shortest frame still saturates somewhere, "
                  "add one a quarter as long, down to this (the shortest given: never add)")
      ->check(rf::positive())
      ->capture_default_str();
  tool.app.add_option("--width", req.width, "sim: pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  tool.app.add_option("--height", req.height, "sim: pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  tool.app.add_option("--gain", req.camera.gain, "sim: exposure per unit radiance and second (1 = white)")
      ->capture_default_str();
  tool.app.add_option("--full-well", req.camera.full_well, "sim: photo-electrons at white (shot noise; 0: no noise)")
      ->check(rf::non_negative())
      ->capture_default_str();
  tool.app.add_option("--read-noise", req.camera.read_noise, "sim: read noise, electrons")
      ->check(rf::non_negative())
      ->capture_default_str();
  tool.app.add_option("--seed", req.camera.seed, "sim: noise seed")->capture_default_str();
  tool.app
      .add_option("--first-frame", req.first_frame,
                  "number the frames from this (sim: the noise of frame k is "
                  "seeded by the camera's seed, the id and k)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  tool.app.add_option("--rig", req.rig, "sim: light the scene as the DMX side left the virtual rig (rf/rig/1) ...");
  tool.app.add_option("--rig-state", req.rig_state, "... in this state (rf/rig-state/1, written by dmx-aim)");
  tool.app.add_option("--out-dir", out_dir, "folder for the frames (frame-<k>.png)");
  tool.app.add_option("-o,--output", out, "bracket manifest (default: <out-dir>/bracket.json)");
  tool.app.add_option("--list", list, "gphoto2: list the files in this camera folder and exit");
  tool.app.add_option("--download", download, "gphoto2: copy this file from the camera into --out-dir and exit");
  return tool.run(argc, argv, [&] {
    if (!list.empty()) {
      for (const auto& f : rf::gphoto_list(camera, list)) std::printf("%s\n", f.c_str());
      return;
    }
    if (out_dir.empty()) throw rf::UsageError("", "give --out-dir for the frames");
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw rf::Error(out_dir, "", "cannot create the folder: " + ec.message());
    if (!download.empty()) {
      rf::gphoto_download(camera, download, out_dir + "/" + download.substr(download.find_last_of('/') + 1));
      return;
    }
    if (!set_path.empty()) {
      const rf::DirectionSet set = rf::read_set(set_path);
      const size_t i = rf::index_of(set, id, set_path);
      req.dir = set.dirs[i], req.id = id;
      if (!set.kernels[i].empty() && req.kernel == "narrow") req.kernel = set.kernels[i];
    } else if (theta_deg >= 0) {
      req.dir = rf::dir_from_theta_phi(theta_deg * M_PI / 180, phi_deg * M_PI / 180), req.id = std::max(id, 0);
    } else if (!req.rig.empty() && !req.rig_state.empty()) {
      req.id = std::max(id, 0);
    } else {
      throw rf::UsageError("", "give --set and --id, --theta-deg, or --rig and --rig-state");
    }
    for (double ms : exposures_ms) {
      if (!(ms > 0)) throw rf::UsageError("--exposures-ms", "exposures must be positive");
      req.exposures_s.push_back(ms / 1000);
      if (!rf::flicker_safe(ms / 1000))
        std::fprintf(stderr,
                     "hdr-shoot: --exposures-ms: %g ms is not a multiple of 20 ms: 50 Hz mains flicker may show\n", ms);
    }
    req.out_dir = out_dir;
    std::vector<std::string> added;
    const rf::Shot shot = rf::shoot_until_unclipped(
        [&](const rf::ShotRequest& r) {
          return camera.rfind("gphoto2", 0) == 0 ? rf::gphoto_shoot(camera, r) : rf::shoot(camera, r);
        },
        req, min_exposure_ms / 1000, &added);
    if (!added.empty()) {
      std::string list;
      for (const auto& l : added) list += (list.empty() ? "" : ", ") + l;
      std::fprintf(stderr,
                   "hdr-shoot: highlights saturate in the shortest exposure given: added %s s (below 20 ms mains "
                   "flicker may show in them)\n",
                   list.c_str());
    }
    rf::json frames = rf::json::array();
    for (const auto& f : shot.frames)
      frames.push_back({{"file", f.file}, {"exposure_s", f.exposure_s}, {"label", f.label}});
    rf::json doc{{"schema", "rf/bracket/1"},
                 {"camera", camera},
                 {"id", req.id},
                 {"kernel", req.kernel},
                 {"theta_rad", rf::theta_of(shot.lit_dir)},
                 {"phi_rad", rf::phi_of(shot.lit_dir)},
                 {"frames", frames}};
    if (shot.source_id >= 0) doc["source_id"] = shot.source_id;
    doc["producer"] = rf::producer(tool.name(), tool.args(),
                                   set_path.empty() ? std::vector<std::string>{} : std::vector<std::string>{set_path});
    rf::write_manifest(out.empty() ? out_dir + "/bracket.json" : out, doc, "bracket");
  });
}
