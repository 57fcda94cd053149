// The capture step on a rig (paper section 5), real or virtual alike: for every direction of a set without an image
// yet, in the order rig-plan gives for the least head travel, aim the head over DMX (shots/<id>/aim.json), wait
// until it is still, take a bracket (shots/<id>/bracket.json), merge it with the session's response and divide the
// calibration's brightness out (images/<id>.exr); then the capture manifest, written last. The rig is one physical
// thing: the whole step holds its lock. Every file is a fact: a killed capture resumes at the first direction
// without a complete bracket, and no bracket is taken twice.
#pragma once
#include <string>
#include <vector>

#include "field/analysis_cache.hpp"
#include "sim/camera.hpp"

namespace rf {

struct CaptureRequest {
  std::string set_path;
  std::string images = "images";  // <images>/<id>.exr
  std::string shots = "shots";    // <shots>/<id>/{aim,bracket}.json and the frames
  std::string record;             // rf/capture/1, written last ("" = none, as for --no-merge)
  std::string plan;               // rf/plan/1 kept beside the record: the order (made when missing)
  std::string rig = "rig/rig.json", calibration = "calibration.json",
              state =
                  "rig-state.json";  // rig "": no heads
                                     // to aim, the camera lights the direction itself (no plan, no DMX, brightness 1)
  std::string response = "response.json";
  std::string lock = "rig.lock";
  std::string camera = "sim";  // sim[:SCENE] (the virtual rig as DMX left it), exec:CMD, gphoto2[:MODEL@PORT]
  std::string dmx = "sim";
  double keep_alive_s = 1;  // network DMX: resend the frame this often (0: never)
  std::vector<double> exposures_s{0.02, 0.08, 0.2, 1.0};
  double min_exposure_s = 0.00025;
  int width = 64, height = 64;  // sim: the frames' size (exec and gphoto2 cameras give their own)
  CameraModel camera_model;
  bool merge = true;
  AnalysisEntries analysis;  // each merged image stored as the analysis sees it (capture --analysis-cache)
  bool dry_run = false;      // plan, aim and wait, print each aim: no shutter, no file but the rig state
};

// The rig's lock, held while the object lives (flock: released by the kernel when the process ends, however it
// ends). Waiting for it is said once on stderr.
class RigLock {
 public:
  RigLock(const std::string& path, const std::string& tool);
  ~RigLock();
  RigLock(const RigLock&) = delete;
  RigLock& operator=(const RigLock&) = delete;

 private:
  int fd_ = -1;
};

// Runs the step; `tool` and `args` name the producer in the manifests it writes. Notes (clipped images, frames
// added below the shortest exposure, the lock being waited for) go to stderr as one line each.
void capture(const CaptureRequest& req, const std::string& tool, const std::vector<std::string>& args);

}  // namespace rf
