#include "capture/shoot.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "capture/replay.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "device/rig_setup.hpp"
#include "hdr/bracket.hpp"
#include "image/exr.hpp"
#include "light/kernel.hpp"
#include "sim/scene.hpp"
#include "sim/stage.hpp"

namespace rf {

namespace {

std::string frame_path(const ShotRequest& r, size_t k) {
  return r.out_dir + "/frame-" + std::to_string(r.first_frame + k) + ".png";
}

Shot expose_all(const Image& radiance, const ShotRequest& req) {
  Shot s;
  s.lit_dir = req.dir;
  for (size_t k = 0; k < req.exposures_s.size(); ++k) {
    const std::string f = frame_path(req, k);
    write_png(f, expose(radiance, req.exposures_s[k], req.camera,
                        (static_cast<uint64_t>(req.id) << 16) + req.first_frame + k));
    s.frames.push_back({f, req.exposures_s[k], exposure_label(req.exposures_s[k])});
  }
  return s;
}

Shot shoot_exec(const std::string& cmd, const ShotRequest& req) {  // a PNG per frame
  Shot s;
  s.lit_dir = req.dir;
  for (size_t k = 0; k < req.exposures_s.size(); ++k) {
    const std::string f = frame_path(req, k);
    const std::string tmp = f + ".exec.png";
    run_exec_camera(cmd,
                    {{"RF_THETA_RAD", attr_number(theta_of(req.dir))},
                     {"RF_PHI_RAD", attr_number(phi_of(req.dir))},
                     {"RF_KERNEL", req.kernel},
                     {"RF_EXPOSURE_S", attr_number(req.exposures_s[k])},
                     {"RF_ID", std::to_string(req.id)},
                     {"RF_FRAME", std::to_string(req.first_frame + k)}},
                    tmp, "for the frame of " + exposure_label(req.exposures_s[k]) + " s");
    const Image8 frame = read_png(tmp);  // it must be a PNG; then it becomes the frame (atomically)
    std::remove(tmp.c_str());
    write_png(f, frame);
    s.frames.push_back({f, req.exposures_s[k], exposure_label(req.exposures_s[k])});
  }
  return s;
}

struct LitHead {
  int stage_head;
  HeadState state;
};
// The one head that is on in the state, as the hidden stage's head of the same name.
LitHead lit_head(const Stage& stage, const std::string& rig_path, const std::string& state_path) {
  const Rig rig = read_rig(rig_path);
  const RigState st = read_rig_state(state_path, rig);
  int lit = -1;
  for (size_t k = 0; k < rig.heads.size(); ++k)
    if (st.heads[k].on) {
      if (lit >= 0) throw Error(state_path, "", "more than one head is on: the virtual rig lights one at a time");
      lit = static_cast<int>(k);
    }
  if (lit < 0) throw Error(state_path, "", "no head is on: run dmx-aim first");
  int sh = 0;
  while (sh < static_cast<int>(stage.heads.size()) && stage.heads[sh].name != rig.heads[lit].name) ++sh;
  if (sh == static_cast<int>(stage.heads.size()))
    throw Error(rig_path, "heads", "the virtual rig has no head \"" + rig.heads[lit].name + "\"");
  return {sh, st.heads[lit]};
}

}  // namespace

void run_exec_camera(const std::string& cmd, const std::vector<std::pair<std::string, std::string>>& env,
                     const std::string& out, const std::string& what) {
  for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
  setenv("RF_OUT", out.c_str(), 1);
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !file_exists(out)) {
    std::remove(out.c_str());
    throw Error(cmd, "",
                "the exec camera " +
                    std::string(rc != 0 ? "failed (exit " + std::to_string(WEXITSTATUS(rc)) + ")"
                                        : "wrote no frame at $RF_OUT") +
                    " " + what);
  }
}

Image fisheye_as_left(const std::string& rig_path, const std::string& state_path, int size) {
  const Stage stage = hidden_stage();
  const LitHead lit = lit_head(stage, rig_path, state_path);
  return fisheye_photo(stage, lit.stage_head, lit.state.pan_deg, lit.state.tilt_deg, size);
}

Shot gphoto_shoot(const std::string& camera, const ShotRequest& req) {
  Shot shot;
  shot.lit_dir = req.dir;
  for (const GphotoFrame& f : gphoto_bracket(camera, req.exposures_s, req.out_dir, req.first_frame))
    shot.frames.push_back({f.file, f.exposure_s, f.label});
  return shot;
}

Shot shoot(const std::string& camera, const ShotRequest& req) {
  if (camera == "sim" || camera.rfind("sim:", 0) == 0) {
    const std::string scene = camera == "sim" ? "bottle" : camera.substr(4);
    RenderOptions opt;
    opt.width = req.width, opt.height = req.height;
    if (req.rig.empty())
      return expose_all(render(make_scene(scene), Camera(), load_kernel(req.kernel), req.dir, opt), req);
    // the virtual rig as DMX left it: the head that is on, through the hidden geometry
    const Stage stage = hidden_stage();
    const LitHead lit = lit_head(stage, req.rig, req.rig_state);
    const int sh = lit.stage_head;
    const HeadState& hs = lit.state;
    const Spot sp = spot(stage, sh, hs.pan_deg, hs.tilt_deg);
    Shot s;
    if (!sp.on_cloth) {
      Image black = render(make_scene("empty"), Camera(), load_kernel("narrow"), Vec3(0, 0, 1), opt);
      s = expose_all(black, req);
    } else {
      Image radiance = render(make_scene(scene), Camera(), load_kernel(hs.frost ? "wide" : "narrow"), sp.dir, opt);
      for (float& v : radiance.rgb) v = static_cast<float>(v * sp.irradiance / kStageUnitIrradiance);
      s = expose_all(radiance, req);
      s.lit_dir = sp.dir;
    }
    return s;
  }
  if (camera.rfind("replay:", 0) == 0) {
    const DenseSource src = open_dense_source(camera.substr(7));
    const int i = nearest(src, req.dir);
    Shot s = expose_all(read_source_image(src, i), req);
    s.lit_dir = src.dirs[i], s.source_id = src.ids[i];
    return s;
  }
  if (camera.rfind("exec:", 0) == 0) return shoot_exec(camera.substr(5), req);
  throw Error("", "--camera",
              "is \"" + camera + "\"; expected sim[:SCENE], replay:PATH, exec:CMD or gphoto2[:MODEL@PORT]");
}

Shot shoot_until_unclipped(const std::function<Shot(const ShotRequest&)>& take, const ShotRequest& req,
                           double min_exposure_s, std::vector<std::string>* added) {
  Shot shot = take(req);
  auto shortest = [&] {
    size_t k = 0;
    for (size_t i = 1; i < shot.frames.size(); ++i)
      if (shot.frames[i].exposure_s < shot.frames[k].exposure_s) k = i;
    return shot.frames[k];
  };
  auto saturates = [](const std::string& file) {
    const Image8 f = read_frame(file);
    return std::find(f.rgb.begin(), f.rgb.end(), 255) != f.rgb.end();
  };
  for (ShotFrame s = shortest(); s.exposure_s / 4 >= min_exposure_s * (1 - 1e-9) && saturates(s.file); s = shortest()) {
    ShotRequest more = req;
    more.exposures_s = {s.exposure_s / 4};
    more.first_frame = static_cast<int>(shot.frames.size());
    const Shot extra = take(more);
    shot.frames.insert(shot.frames.end(), extra.frames.begin(), extra.frames.end());
    if (added) added->push_back(extra.frames.back().label);
    if (!(extra.frames.back().exposure_s < s.exposure_s)) break;  // the camera offers nothing shorter
  }
  return shot;
}

}  // namespace rf
