#include "capture/fisheye.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "calib/aim.hpp"
#include "capture/capture.hpp"
#include "capture/shoot.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "device/dmx.hpp"
#include "device/gphoto.hpp"
#include "device/rig_setup.hpp"
#include "hdr/bracket.hpp"
#include "image/exr.hpp"

namespace rf {

namespace {

// The square at the image's centre, of its short side.
Image centre_square(const Image& img) {
  if (img.width == img.height) return img;
  const int s = std::min(img.width, img.height), x0 = (img.width - s) / 2, y0 = (img.height - s) / 2;
  Image out;
  out.width = out.height = s;
  out.attrs = img.attrs;
  out.rgb.resize(static_cast<size_t>(s) * s * 3);
  for (int y = 0; y < s; ++y)
    for (int x = 0; x < s; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y)[c] = img.at(x0 + x, y0 + y)[c];
  return out;
}

}  // namespace

void shoot_fisheye(const FisheyeRequest& req, const std::string& tool, const std::vector<std::string>& args) {
  const bool sim = req.camera == "sim", gphoto = req.camera.rfind("gphoto2", 0) == 0;
  if (!sim && !gphoto && req.camera.rfind("exec:", 0) != 0)
    throw UsageError("--camera", "is \"" + req.camera + "\"; expected sim, exec:CMD or gphoto2[:MODEL@PORT]");
  const bool bracketed = !req.exposures_s.empty();
  if (sim && bracketed)
    throw UsageError("--exposures-ms", "the virtual fish-eye takes one linear photograph: no bracket");
  if (gphoto && !bracketed) throw UsageError("--camera", "gphoto2 takes brackets: give --exposures-ms");
  const bool merge = !bracketed || !req.response.empty();
  const DmxTarget target = parse_dmx_target(req.dmx);
  const RigLock lock(req.lock, tool);
  const Rig rig = read_rig(req.rig);
  RigState state = read_rig_state(req.state, rig);
  const Response response = bracketed && merge ? read_response(req.response) : linear_response();
  std::error_code ec;
  std::filesystem::create_directories(req.out_dir, ec);
  if (ec) throw Error(req.out_dir, "", "cannot create the folder: " + ec.message());
  DmxLink link(target, static_cast<uint8_t>(state.sequence), req.keep_alive_s);
  bool first = true;
  int side = bracketed ? 0 : req.size;  // the photographs' size, all alike: a bracket camera's first sets it
  json list = json::array();
  for (size_t h = 0; h < rig.heads.size(); ++h)
    for (double p = req.pan_from_deg; p <= req.pan_to_deg + 1e-9; p += req.step_deg)
      for (double t = req.tilt_from_deg; t <= req.tilt_to_deg + 1e-9; t += req.step_deg) {
        char name[64];
        std::snprintf(name, sizeof name, "h%zu-p%03.0f-t%03.0f", h, p, t);
        const std::string file = req.out_dir + "/" + name + ".exr", dir = req.out_dir + "/" + name;
        const std::string bracket_path = dir + "/bracket.json";
        // the head where its channels put it (16-bit steps), as the photograph records it
        RigState aimed = state;
        double settle = aim_head_at(rig, aimed, static_cast<int>(h), p, t, "narrow");
        list.push_back(
            {{"head", h}, {"pan_deg", aimed.heads[h].pan_deg}, {"tilt_deg", aimed.heads[h].tilt_deg}, {"file", file}});
        if (merge && keep_existing_image(tool, file, side, side)) {
          if (!side) side = exr_size(file).first;
          continue;
        }
        const std::string what =
            "for " + rig.heads[h].name + " at pan " + std::to_string(p) + ", tilt " + std::to_string(t);
        if (!bracketed || !bracket_complete(bracket_path)) {
          state = aimed;
          link.send(state.universe);
          state.sequence = link.sequence();
          write_rig_state(req.state, rig, state);
          if (first && link.may_have_lapsed()) settle = std::max(settle, worst_travel_s(rig));
          first = false;
          if (target.kind != DmxTarget::sim) std::this_thread::sleep_for(std::chrono::duration<double>(settle));
          const std::vector<std::pair<std::string, std::string>> env{
              {"RF_HEAD", rig.heads[h].name},
              {"RF_PAN_DEG", std::to_string(state.heads[h].pan_deg)},
              {"RF_TILT_DEG", std::to_string(state.heads[h].tilt_deg)},
              {"RF_SIZE", std::to_string(req.size)}};
          if (sim) {
            write_exr(file, fisheye_as_left(req.rig, req.state, req.size), PixelFormat::half);
          } else if (!bracketed) {
            const std::string tmp = file + ".exec.exr";
            run_exec_camera(req.camera.substr(5), env, tmp, what);
            Image img = read_exr(tmp);
            std::remove(tmp.c_str());
            if (img.width != req.size || img.height != req.size)
              throw Error(req.camera.substr(5), "",
                          "photographed " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                              ", not the --size " + std::to_string(req.size) + " square asked for");
            write_exr(file, img, PixelFormat::half);
          } else {
            std::filesystem::create_directories(dir, ec);
            if (ec) throw Error(dir, "", "cannot create the folder: " + ec.message());
            ShotRequest sr;
            sr.out_dir = dir, sr.exposures_s = req.exposures_s;
            const Shot shot = shoot_until_unclipped(
                [&](const ShotRequest& r) {
                  link.check();  // a frame that lapsed during the settle or an earlier exposure: the light is not known
                  if (gphoto) return gphoto_shoot(req.camera, r);
                  Shot s;
                  for (size_t k = 0; k < r.exposures_s.size(); ++k) {
                    const int n = r.first_frame + static_cast<int>(k);
                    const std::string frame = dir + "/frame-" + std::to_string(n) + ".png";
                    auto e = env;
                    e.push_back({"RF_EXPOSURE_S", attr_number(r.exposures_s[k])}),
                        e.push_back({"RF_FRAME", std::to_string(n)});
                    run_exec_camera(req.camera.substr(5), e, frame,
                                    what + ", the frame of " + attr_number(r.exposures_s[k]) + " s");
                    s.frames.push_back({frame, r.exposures_s[k], exposure_label(r.exposures_s[k])});
                  }
                  return s;
                },
                sr, req.min_exposure_s, nullptr);
            json frames = json::array();
            for (const auto& f : shot.frames)
              frames.push_back({{"file", f.file}, {"exposure_s", f.exposure_s}, {"label", f.label}});
            json doc{{"schema", "rf/bracket/1"},
                     {"camera", req.camera},
                     {"head", rig.heads[h].name},
                     {"pan_deg", state.heads[h].pan_deg},
                     {"tilt_deg", state.heads[h].tilt_deg},
                     {"frames", frames}};
            doc["producer"] = producer(tool, args, {req.rig});
            write_manifest(bracket_path, doc, "bracket");
          }
          link.check();
        }
        if (bracketed && merge) {
          MergeStats st;
          const Image img = centre_square(with_file(bracket_path, [&] {
            return merge_bracket(bracket_path, read_bracket(bracket_path), response, 1.0, &st);
          }));
          if (side && img.width != side)
            throw Error(bracket_path, "",
                        "merges to " + std::to_string(img.width) + " pixels square, the first photograph " +
                            std::to_string(side) + ": the camera changed its size mid-calibration");
          side = img.width;
          write_exr(file, img, PixelFormat::half);
        }
      }
  if (!merge) return;  // brackets only: the response is recovered from them first
  json heads = json::array();
  for (const auto& hd : rig.heads) heads.push_back(hd.name);
  json doc{{"schema", "rf/photos/1"},
           {"camera", sim ? "sim:fisheye" : req.camera},
           {"projection", "fisheye"},
           {"heads", heads},
           {"lens_radius_px", req.lens_radius * side},
           {"step_deg", req.step_deg},
           {"dmx", req.dmx},
           {"photos", list}};
  if (bracketed) doc["response"] = req.response;
  doc["producer"] = producer(
      tool, args, bracketed ? std::vector<std::string>{req.rig, req.response} : std::vector<std::string>{req.rig});
  write_manifest(req.out_dir + "/photos.json", doc, "photos");
}

}  // namespace rf
