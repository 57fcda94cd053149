#include "calib/calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/stage.hpp"

namespace rf {
namespace {

constexpr double kDeg = M_PI / 180;

// The calibration of section 5.2 on the virtual rig: fish-eye photographs of every head at pan 0-350 and tilt 135-265
// (one branch: beams from straight up to leaning forward) in 10 degree steps.
const RigCalibration& calibrated() {
  static const RigCalibration c = [] {
    const Stage st = hidden_stage();
    RigCalibration c;
    for (const auto& h : st.heads) c.heads.push_back(h.name);
    for (int h = 0; h < 2; ++h)
      for (int pan = 0; pan < 360; pan += 10)
        for (int tilt = 135; tilt <= 265; tilt += 10) {
          CalSample s = measure_photo(fisheye_photo(st, h, pan, tilt, 192), 0.05, kFisheyeRadiusFraction * 192);
          s.head = h, s.pan_deg = pan, s.tilt_deg = tilt;
          c.samples.push_back(s);
        }
    return c;
  }();
  return c;
}

TEST(Calibration, APhotoGivesTheSpotsDirectionAndBrightness) {
  const Stage st = hidden_stage();
  const CalSample s = measure_photo(fisheye_photo(st, 0, 40, 200, 256), 0.05, kFisheyeRadiusFraction * 256);
  const Spot truth = spot(st, 0, 40, 200);
  ASSERT_TRUE(s.lit && truth.on_cloth);
  EXPECT_LT(std::acos(std::min(1.0, s.dir.dot(truth.dir))), 0.2 * kDeg);
  EXPECT_NEAR(s.brightness / truth.irradiance, 1, 0.03);  // the spot's own irradiance, from its pixels
  // a beam on the floor: nothing lit
  EXPECT_FALSE(spot(st, 0, 0, 0).on_cloth);
  EXPECT_FALSE(measure_photo(fisheye_photo(st, 0, 0, 0, 64), 0.05, kFisheyeRadiusFraction * 64).lit);
}

TEST(Calibration, TheRecoveredMappingHitsTheTruthWithinHalfADegree) {
  const Stage st = hidden_stage();
  const RigCalibration& c = calibrated();
  std::vector<double> err, ratio;
  int reached = 0, asked = 0;
  for (int t = 5; t <= 89; t += 7)
    for (int p = 0; p < 360; p += 13) {
      const Vec3 d = dir_from_theta_phi(t * kDeg, p * kDeg);
      ++asked;
      const Aim a = aim_for(c, d);
      if (a.head < 0) continue;
      ++reached;
      const Spot truth = spot(st, a.head, a.pan_deg, a.tilt_deg);
      ASSERT_TRUE(truth.on_cloth) << t << " " << p;
      err.push_back(std::acos(std::min(1.0, truth.dir.dot(d))) / kDeg);
      ratio.push_back(truth.irradiance / a.brightness);
    }
  std::sort(err.begin(), err.end());
  std::vector<double> r = ratio;
  std::sort(r.begin(), r.end());
  const double med = r[r.size() / 2];
  double flat = 0, fall = 0;
  for (double x : ratio) flat = std::max(flat, std::abs(x / med - 1));
  // the fall-off the correction removes: the true irradiance across the directions aimed at
  std::vector<double> e;
  for (size_t i = 0; i < ratio.size(); ++i) e.push_back(ratio[i]);
  fall = 0;
  {
    double lo = 1e300, hi = 0;
    for (int t = 5; t <= 75; t += 7)
      for (int p = 0; p < 360; p += 13) {
        const Aim a = aim_for(c, dir_from_theta_phi(t * kDeg, p * kDeg));
        if (a.head < 0) continue;
        const double E = spot(st, a.head, a.pan_deg, a.tilt_deg).irradiance;
        lo = std::min(lo, E), hi = std::max(hi, E);
      }
    fall = hi / lo;
  }
  std::printf(
      "      %d of %d directions reached; aim error median %.3f, worst %.3f degrees; irradiance varies %.2fx, "
      "corrected within %.2f%%\n",
      reached, asked, err[err.size() / 2], err.back(), fall, 100 * flat);
  EXPECT_EQ(reached, asked);  // theta 5-89: the whole upper hemisphere
  EXPECT_LT(err.back(), 0.5);
  EXPECT_LT(flat, 0.02);
  EXPECT_GT(fall, 1.2);  // there is a fall-off to flatten
}

}  // namespace
}  // namespace rf
