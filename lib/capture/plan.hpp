// The order of a capture (paper section 5, 8.3): which head lights each direction and in which order, so that
// the heads travel least; and the rig time it costs: moves (the slower axis at the head's speed), settles,
// exposures and downloads.
#pragma once
#include <string>
#include <vector>

#include "calib/calibration.hpp"
#include "core/manifest.hpp"
#include "device/rig_setup.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

struct PlanShot {
  int index;  // into the directions given
  int head;
  double pan_deg, tilt_deg, brightness;
  double move_s;  // travel + settle of its head from where that head was
};

struct PlanCost {
  double move_s = 0, exposure_s = 0, download_s = 0;
  double total() const { return move_s + exposure_s + download_s; }
};

struct CaptureTimes {
  double exposure_s = 1.3;  // the bracket's exposures
  double download_s = 4;    // the bracket's downloads and camera overhead
};

// As given: the directions in order, each with the calibration's preferred head.
std::vector<PlanShot> plan_as_given(const RigCalibration& c, const Rig& rig, const std::vector<Vec3>& dirs,
                                    const RigState& start);
// Ordered: greedy nearest next (over every head that reaches each direction, a brightness at least half the best),
// then 2-opt (stretches of up to 48 shots) while it shortens the moves. Directions no head reaches are an error.
std::vector<PlanShot> plan_ordered(const RigCalibration& c, const Rig& rig, const std::vector<Vec3>& dirs,
                                   const RigState& start);
PlanCost plan_cost(const std::vector<PlanShot>& p, const CaptureTimes& t);

// Which directions of a set a plan takes, and how.
struct PlanScope {
  int only_iteration = -1;    // only the directions this iteration inserted (-1: all)
  std::string missing;        // only those without an image <missing>/<id>.exr yet ("" = all)
  bool by_iteration = false;  // each iteration's directions in turn, as an adaptive session takes them
};
// rf/plan/1 without its producer: the shots in order (id, iteration, head, pan, tilt, move), the rig time as given
// and ordered. Errors name set_path.
json plan_document(const DirectionSet& set, const std::string& set_path, const RigCalibration& cal, const Rig& rig,
                   RigState state, const PlanScope& scope, const CaptureTimes& times);

}  // namespace rf
