// The real camera through libgphoto2 (hdr-shoot --camera gphoto2[:MODEL@PORT]). One camera session per process:
// libgphoto2 must not be driven from several threads at once, so nothing here is called in parallel.
// Capture needs a camera; the download path and the logic around capture (the shutter choice, retries on a busy
// camera) are tested here: downloads against libgphoto2's "Directory Browse" camera on a disk: port.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "rig/shoot.hpp"

namespace rf {

// "gphoto2" = the first camera found; "gphoto2:MODEL@PORT", e.g. "gphoto2:Directory Browse@disk:/tmp/card".
struct GphotoSpec {
  std::string model, port;
};
GphotoSpec parse_gphoto_spec(const std::string& camera);

// A shutter-speed label in seconds: "1/50" -> 0.02, "0.3" -> 0.3, "2" or "2s" or "2\"" -> 2; NaN for "bulb" etc.
double shutter_seconds(const std::string& label);
// The choice nearest to t in log time (-1 if none parses).
int nearest_shutter(const std::vector<std::string>& choices, double t_s);

// Runs fn until it returns something other than GP_ERROR_CAMERA_BUSY, at most `tries` times, sleeping
// `delay_ms` (doubling) in between; returns its last result.
int retry_busy(const std::function<int()>& fn, int tries, int delay_ms);

std::vector<std::string> gphoto_list(const std::string& camera, const std::string& folder);
// Copies FOLDER/NAME from the camera to `dest` (atomically).
void gphoto_download(const std::string& camera, const std::string& camera_path, const std::string& dest);
// For each exposure: set the shutter speed nearest to it (the label set is recorded), capture, download.
Shot gphoto_shoot(const std::string& camera, const ShotRequest& req);

}  // namespace rf
