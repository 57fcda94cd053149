// Calibration of the rig (paper section 5.2): for each head, pan and tilt in even steps, the fish-eye camera at the
// object photographs the spot on the cloth; the light direction is the intensity-weighted mean direction of the
// pixels above a noise threshold, the brightness factor their irradiance at the object (sum of L x solid angle).
// The table then answers both ways: (head, pan, tilt) -> direction and brightness, and a direction -> the
// preferred head and its pan and tilt.
#pragma once
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "image/exr.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct CalSample {
  int head = 0;
  double pan_deg = 0, tilt_deg = 0;
  bool lit = false;  // false: no pixel above the threshold (the beam on the floor, or outside the lens)
  Vec3 dir;
  double brightness = 0;
  int pixels = 0;
};

// One fish-eye photograph (equidistant, looking up, top toward +y, centred; radius_px: pixels from the centre to 90
// degrees).
CalSample measure_photo(const Image& fisheye, double threshold, double radius_px);

struct RigCalibration {
  std::vector<std::string> heads;
  double step_deg = 10;
  std::vector<CalSample> samples;
};

json calibration_to_json(const RigCalibration& c);
RigCalibration read_calibration(const std::string& path);

struct Aim {
  int head = -1;  // -1: no head reaches the direction
  double pan_deg = 0, tilt_deg = 0;
  double brightness = 0;  // the factor to divide the image by (unit source power, section 5.1)
};
// The preferred head for d (the brightest that reaches it), with the pan and tilt at which the table, interpolated
// (Catmull-Rom over pan and tilt), gives d: Gauss-Newton from the head's sample nearest to d, so it stays on that
// sample's branch (a head also reaches a direction with pan + 180 and the tilt mirrored, or pan + 360).
Aim aim_for(const RigCalibration& c, const Vec3& d);
// The same with a given head (head = -1 in the result where it does not reach d).
Aim aim_with(const RigCalibration& c, const Vec3& d, int head);

}  // namespace rf
