// The real camera through libgphoto2 (hdr-shoot --camera gphoto2[:MODEL@PORT]). One camera session per process:
// libgphoto2 must not be driven from several threads at once, so nothing here is called in parallel.
// Capture needs a camera; the download path and the logic around capture (the shutter choice, retries on a busy
// camera) are tested here: downloads against libgphoto2's "Directory Browse" camera on a disk: port.
#pragma once
#include <functional>
#include <string>
#include <vector>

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
// The camera's own name for an exposure: "1/50" when 1/t is a whole number, else seconds ("0.3", "2").
std::string exposure_label(double t_s);
// Exposures that are not whole multiples of 20 ms let 50 Hz flicker (100 Hz in the light) into the bracket.
bool flicker_safe(double t_s);

struct GphotoFrame {
  std::string file;
  double exposure_s;  // as the camera took it (its nearest shutter speed)
  std::string label;  // the shutter speed set
};
// For each exposure: set the shutter speed nearest to it (the label set is recorded), capture, download to
// <out_dir>/frame-<k><the camera's extension>, k counting from first_frame.
std::vector<GphotoFrame> gphoto_bracket(const std::string& camera, const std::vector<double>& exposures_s,
                                        const std::string& out_dir, int first_frame);

}  // namespace rf
