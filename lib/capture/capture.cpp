#include "capture/capture.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "calib/aim.hpp"
#include "capture/plan.hpp"
#include "capture/shoot.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "device/gphoto.hpp"
#include "field/field.hpp"
#include "hdr/bracket.hpp"
#include "image/exr.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

namespace {

void wait_s(double s) {
  if (s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string ids_list(const std::vector<int>& ids) {
  std::string s;
  for (size_t k = 0; k < ids.size() && k < 10; ++k) s += (k ? " " : "") + std::to_string(ids[k]);
  return ids.size() > 10 ? s + " ..." : s;
}

// The order of the shots: the plan kept beside the record (made now for the directions still without an image),
// then any other direction of the set; and the head the plan chose for each of its shots.
struct CaptureOrder {
  std::vector<int> ids;
  std::map<int, std::string> head;
};

CaptureOrder capture_order(const CaptureRequest& req, const DirectionSet& set, const Rig& rig,
                           const RigCalibration& cal, const std::string& tool, const std::vector<std::string>& args) {
  CaptureOrder order;
  if (!req.rig.empty() && !req.plan.empty()) {
    if (!file_exists(req.plan)) {
      PlanScope scope;
      scope.missing = req.images;
      CaptureTimes times;
      times.exposure_s = 0;
      for (double t : req.exposures_s) times.exposure_s += t;
      // from the heads at rest, not from where they are: where a killed step left them must not change the plan
      // (its head choices change the images), so that a resumed session is the same as an uninterrupted one
      json doc = plan_document(set, req.set_path, cal, rig, read_rig_state("", rig), scope, times);
      doc["producer"] = producer(tool, args, {req.set_path, req.rig, req.calibration});
      write_manifest(req.plan, doc, "plan");
    }
    const json plan = read_manifest(req.plan, "plan");  // kept: a range-for over a temporary's member would dangle
    for (const auto& s : plan["shots"]) order.ids.push_back(s["id"]), order.head[s["id"]] = s["head"];
  }
  std::set<int> seen(order.ids.begin(), order.ids.end());
  for (int id : set.ids)
    if (seen.insert(id).second) order.ids.push_back(id);
  return order;
}

// What hdr-shoot's record holds for one bracket (rf/bracket/1): the direction actually lit and the frames.
json bracket_document(const CaptureRequest& req, int id, const std::string& kernel, const Shot& shot,
                      const std::vector<std::string>& inputs, const std::string& tool,
                      const std::vector<std::string>& args) {
  json frames = json::array();
  for (const auto& f : shot.frames)
    frames.push_back({{"file", f.file}, {"exposure_s", f.exposure_s}, {"label", f.label}});
  json doc{{"schema", "rf/bracket/1"},
           {"camera", req.camera},
           {"id", id},
           {"kernel", kernel},
           {"theta_rad", theta_of(shot.lit_dir)},
           {"phi_rad", phi_of(shot.lit_dir)},
           {"frames", frames}};
  doc["producer"] = producer(tool, args, inputs);
  return doc;
}

// The step's record (rf/capture/1): every image of the set, all of one size.
json capture_document(const CaptureRequest& req, const DirectionSet& set, bool rigless, const std::string& tool,
                      const std::vector<std::string>& args) {
  json images = json::array();
  int w = 0, h = 0;
  for (size_t i = 0; i < set.ids.size(); ++i) {
    const std::string file = image_path(req.images, set.ids[i]);
    const auto [iw, ih] = exr_size(file);
    if (i == 0) w = iw, h = ih;
    if (iw != w || ih != h)
      throw Error(file, "",
                  "is " + std::to_string(iw) + "x" + std::to_string(ih) + ", the first image " + std::to_string(w) +
                      "x" + std::to_string(h) + ": the camera changed its size mid-session");
    json e{{"id", set.ids[i]}, {"file", file}, {"theta_rad", theta_of(set.dirs[i])}, {"phi_rad", phi_of(set.dirs[i])}};
    if (!set.kernels[i].empty()) e["kernel"] = set.kernels[i];
    images.push_back(e);
  }
  json doc{{"schema", "rf/capture/1"},
           {"camera", rigless ? "hdr-" + req.camera : "rig:" + req.camera + " (dmx " + req.dmx + ")"},
           {"kernel", set.kernels.empty() || set.kernels[0].empty() ? "narrow" : set.kernels[0]},
           {"width", w},
           {"height", h},
           {"set", req.set_path},
           {"images", images}};
  doc["producer"] = producer(tool, args,
                             rigless ? std::vector<std::string>{req.set_path, req.response}
                                     : std::vector<std::string>{req.set_path, req.rig, req.calibration, req.response});
  return doc;
}

}  // namespace

RigLock::RigLock(const std::string& path, const std::string& tool) {
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path, "", std::string("cannot open the rig lock: ") + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  std::fprintf(stderr, "%s: %s: another capture holds the rig; waiting for it\n", tool.c_str(), path.c_str());
  if (flock(fd_, LOCK_EX) != 0) throw Error(path, "", std::string("cannot lock the rig: ") + std::strerror(errno));
}

RigLock::~RigLock() { close(fd_); }

void capture(const CaptureRequest& req, const std::string& tool, const std::vector<std::string>& args) {
  const bool sim = req.camera == "sim" || req.camera.rfind("sim:", 0) == 0;
  const bool gphoto = req.camera.rfind("gphoto2", 0) == 0;
  if (!sim && !gphoto && req.camera.rfind("exec:", 0) != 0)
    throw UsageError("--camera", "is \"" + req.camera + "\"; expected sim[:SCENE], exec:CMD or gphoto2[:MODEL@PORT]");
  const bool rigless = req.rig.empty();
  if (rigless && req.dry_run) throw UsageError("--dry-run", "needs a rig (--rig): without one there is nothing to aim");
  const DmxTarget target = parse_dmx_target(rigless ? "sim" : req.dmx);
  const RigLock lock(req.lock, tool);
  const DirectionSet set = read_set(req.set_path);
  Rig rig;
  RigCalibration cal;
  if (!rigless) rig = read_rig(req.rig), cal = read_calibration(req.calibration);
  RigState state = read_rig_state(rigless ? "" : req.state, rig);
  const Response response = req.merge && !req.dry_run ? read_response(req.response) : linear_response();
  for (double t : req.exposures_s)
    if (!flicker_safe(t))
      std::fprintf(stderr, "%s: --exposures-ms: %g ms is not a multiple of 20 ms: 50 Hz mains flicker may show\n",
                   tool.c_str(), t * 1000);

  // What is there already: an image whole (kept), or a complete bracket to merge. Only a direction with neither is
  // aimed and shot, so a step with nothing left to shoot (a session that stopped early and carries its set on, or a
  // re-run after a kill once every bracket was taken) needs no receiver and no camera.
  const auto bracket_of = [&](int id) { return req.shots + "/" + std::to_string(id) + "/bracket.json"; };
  std::vector<char> kept(set.ids.size(), 0), to_shoot(set.ids.size(), 0);
  for (size_t i = 0; i < set.ids.size(); ++i) {
    // a real or exec camera gives its own size; the manifest checks that it kept it
    kept[i] = req.merge &&
              keep_existing_image(tool, image_path(req.images, set.ids[i]), sim ? req.width : 0, sim ? req.height : 0);
    to_shoot[i] = !kept[i] && (req.dry_run || !bracket_complete(bracket_of(set.ids[i])));
  }
  const bool any_shot = std::find(to_shoot.begin(), to_shoot.end(), 1) != to_shoot.end();
  // the DMX output first: a receiver that is not there stops the step before anything is written
  DmxLink link(any_shot ? target : parse_dmx_target("sim"), static_cast<uint8_t>(state.sequence), req.keep_alive_s);

  const CaptureOrder order = capture_order(req, set, rig, cal, tool, args);
  std::map<int, size_t> index;
  for (size_t i = 0; i < set.ids.size(); ++i) index[set.ids[i]] = i;

  bool first_aim = true;
  std::vector<int> clipped, extended;
  int merged = 0, taken = 0;
  std::error_code ec;
  std::filesystem::create_directories(req.images, ec);
  if (ec) throw Error(req.images, "", "cannot create the folder: " + ec.message());
  Progress progress(tool, "directions", order.ids.size(), false);
  for (size_t k = 0; k < order.ids.size(); ++k) {
    progress.update(k);
    const int id = order.ids[k];
    if (!index.count(id))
      throw Error(req.plan, "shots", "names id " + std::to_string(id) + ", which " + req.set_path + " has not");
    const size_t i = index[id];
    const std::string image = image_path(req.images, id);
    if (kept[i]) continue;
    const std::string dir = req.shots + "/" + std::to_string(id);
    const std::string aim_path = dir + "/aim.json", bracket_path = bracket_of(id);
    std::string kernel = set.kernels[i].empty() ? "narrow" : set.kernels[i];
    if (to_shoot[i]) {
      std::filesystem::create_directories(dir, ec);
      if (ec) throw Error(dir, "", "cannot create the folder: " + ec.message());
      if (!rigless) {
        const auto head_it = order.head.find(id);
        const std::string head = head_it != order.head.end() ? head_it->second : "";
        AimResult a;
        try {
          a = aim_rig(rig, req.rig, cal, req.calibration, state, set.dirs[i], kernel, head);
        } catch (const Error& e) {  // name the direction: the set is what the user looks at
          throw Error(req.set_path, "directions",
                      "id " + std::to_string(id) + ": " + e.reason() + " (" + e.file() + ")");
        }
        link.send(state.universe);  // the state is written only once the frame is out
        state.sequence = link.sequence();
        write_rig_state(req.state, rig, state);
        // a network receiver that heard nothing between two processes may have let the heads go to their fail-safe
        double settle = a.settle_s;
        if (first_aim && link.may_have_lapsed()) settle = std::max(settle, worst_travel_s(rig));
        first_aim = false;
        if (target.kind != DmxTarget::sim) wait_s(settle);
        if (req.dry_run) {
          std::printf(
              "%s: id %d: theta %.2f phi %.2f deg: %s pan %.2f tilt %.2f deg, iris %.0f%%%s, %s %.2f s (dry run: "
              "no shutter)\n",
              tool.c_str(), id, theta_of(set.dirs[i]) * 180 / M_PI, phi_of(set.dirs[i]) * 180 / M_PI,
              rig.heads[a.head].name.c_str(), state.heads[a.head].pan_deg, state.heads[a.head].tilt_deg,
              a.record["iris_percent"].get<double>(), a.record["frost"].get<bool>() ? ", frost" : "",
              target.kind == DmxTarget::sim ? "would wait" : "waited", settle);
          std::fflush(stdout);
          continue;
        }
        json aim = a.record;
        aim["dmx"] = req.dmx, aim["sequence"] = state.sequence, aim["id"] = id;
        aim["producer"] = producer(tool, args, {req.set_path, req.rig, req.calibration});
        write_manifest(aim_path, aim, "aim");
      }
      ShotRequest sr;
      sr.dir = set.dirs[i], sr.kernel = kernel, sr.id = id, sr.out_dir = dir;
      sr.width = req.width, sr.height = req.height, sr.camera = req.camera_model;
      sr.exposures_s = req.exposures_s;
      if (sim && !rigless) sr.rig = req.rig, sr.rig_state = req.state;
      std::vector<std::string> added;
      const Shot shot = shoot_until_unclipped(
          [&](const ShotRequest& r) {
            link.check();  // a frame that lapsed during the settle or an earlier exposure: the light is not known
            return gphoto ? gphoto_shoot(req.camera, r) : shoot(req.camera, r);
          },
          sr, req.min_exposure_s, &added);
      link.check();
      if (!added.empty()) extended.push_back(id);
      const json doc = bracket_document(
          req, id, kernel, shot,
          rigless ? std::vector<std::string>{req.set_path} : std::vector<std::string>{req.set_path, aim_path}, tool,
          args);
      write_manifest(bracket_path, doc, "bracket");
      ++taken;
    }
    if (!req.merge) continue;
    const double brightness = rigless ? 1.0 : read_manifest(aim_path, "aim")["brightness"].get<double>();
    MergeStats st;
    const Image img = with_file(bracket_path, [&] {
      return merge_bracket(bracket_path, read_bracket(bracket_path), response, brightness, &st);
    });
    write_exr(image, img, PixelFormat::float32);
    req.analysis.store(image, img, PixelFormat::float32);
    ++merged;
    if (st.saturated) clipped.push_back(id);
  }
  progress.update(order.ids.size());
  if (!extended.empty())
    std::fprintf(stderr,
                 "%s: %zu of %d brackets went on below the shortest exposure given, down to at most %g ms, where "
                 "highlights saturated (ids %s)\n",
                 tool.c_str(), extended.size(), taken, req.min_exposure_s * 1000, ids_list(extended).c_str());
  if (!clipped.empty())
    std::fprintf(stderr,
                 "%s: %zu of %d images have pixels saturated in every frame (ids %s): their highlights are clipped; "
                 "allow shorter exposures (MIN_EXPOSURE_MS) or stop the lens down\n",
                 tool.c_str(), clipped.size(), merged, ids_list(clipped).c_str());
  if (req.dry_run || !req.merge || req.record.empty()) return;
  // the manifest, last: its presence means every image is there
  write_manifest(req.record, capture_document(req, set, rigless, tool, args), "capture");
}

}  // namespace rf
