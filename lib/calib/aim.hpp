// Aiming the rig (paper section 5): the calibration's preferred head (or a given one) at a light direction, with
// the kernel's iris and frost; the other heads keep their position and go dark. Pure: it changes the rig state's
// universe and heads, and the caller sends the universe (dmx.hpp) and writes the state.
#pragma once
#include <string>

#include "calib/calibration.hpp"
#include "core/manifest.hpp"
#include "device/rig_setup.hpp"

namespace rf {

struct AimResult {
  int head = -1;          // index into the rig's heads
  double settle_s = 0;    // travel of the head from where it was, plus its settle
  double brightness = 1;  // the calibration's factor relative to its median lit sample (the image is divided by it)
  json record;            // rf/aim/1 without dmx, sequence, id and producer
};

// head_name "" = the calibration's preferred head. Errors name cal_path or rig_path.
AimResult aim_rig(const Rig& rig, const std::string& rig_path, const RigCalibration& cal, const std::string& cal_path,
                  RigState& state, const Vec3& d, const std::string& kernel, const std::string& head_name);

// Head `head` (of the rig) on at pan and tilt with the kernel's iris and frost, the others dark where they are; the
// settle time of its move (the calibration's photographs aim so, by pan and tilt).
double aim_head_at(const Rig& rig, RigState& state, int head, double pan_deg, double tilt_deg,
                   const std::string& kernel);

// Seconds the slowest head needs from anywhere to anywhere (its whole pan and tilt range) plus its settle: the wait
// after a frame that may have lapsed (a network DMX receiver that lost its source may have moved the heads).
double worst_travel_s(const Rig& rig);

}  // namespace rf
