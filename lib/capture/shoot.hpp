// The camera back ends of hdr-shoot (paper section 5.1): one bracket of 8-bit frames for one light state.
//   sim[:SCENE]   the virtual rig renders SCENE for the light, and its camera (camera.hpp) exposes it
//   replay:PATH   the nearest recorded direction of a dense data set as the radiance, exposed the same way
//   exec:CMD      an external renderer: CMD runs once per frame with RF_THETA_RAD, RF_PHI_RAD, RF_KERNEL,
//                 RF_EXPOSURE_S, RF_ID (the direction's id), RF_FRAME (the frame's number in the bracket) and RF_OUT
//                 (the PNG to write) in its environment
// (gphoto2: the real camera, in gphoto.hpp.)
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "device/gphoto.hpp"
#include "sim/camera.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct ShotRequest {
  // The light: a direction and kernel, or (when rig is set) what the DMX side told the virtual rig: its state
  // decoded through the hidden stage into the spot's direction, irradiance and the kernel of its iris and frost.
  std::string rig, rig_state;
  Vec3 dir;
  std::string kernel = "narrow";
  std::vector<double> exposures_s;
  std::string out_dir;  // frames: <out_dir>/frame-<k>.png, k counting from first_frame
  int first_frame = 0;
  int id = 0;  // the direction's id: with the camera's seed, the noise of its frames
  int width = 64, height = 64;
  CameraModel camera;
};

struct ShotFrame {
  std::string file;
  double exposure_s;
  std::string label;
};

struct Shot {
  std::vector<ShotFrame> frames;
  Vec3 lit_dir;  // the direction actually lit (replay: the nearest recorded one)
  int source_id = -1;
};

Shot shoot(const std::string& camera, const ShotRequest& req);
// The real camera (gphoto2[:MODEL@PORT]): the bracket through libgphoto2 (gphoto.hpp), the direction as asked.
Shot gphoto_shoot(const std::string& camera, const ShotRequest& req);

// An exec camera's one picture: CMD runs with `env` and RF_OUT = `out` in its environment; a non-zero exit, or no
// file at `out` ("wrote no frame"), is an error naming CMD and `what` ("for the frame of 1/50 s"), with nothing left at
// `out`.
void run_exec_camera(const std::string& cmd, const std::vector<std::pair<std::string, std::string>>& env,
                     const std::string& out, const std::string& what);

// The virtual rig's fish-eye calibration camera (section 5.2) photographing the tent as the DMX side left it: the
// head that is on, at the pan and tilt its channels say, through the hidden geometry.
Image fisheye_as_left(const std::string& rig_path, const std::string& state_path, int size);

// The bracket `take` gives for req, then, while its shortest frame still saturates somewhere (a code 255: a
// highlight with no measurement, which a merge could only clip), one frame more a quarter as long, down to
// min_exposure_s or until the camera offers nothing shorter. `added`: the labels of the frames added.
Shot shoot_until_unclipped(const std::function<Shot(const ShotRequest&)>& take, const ShotRequest& req,
                           double min_exposure_s, std::vector<std::string>* added);

}  // namespace rf
