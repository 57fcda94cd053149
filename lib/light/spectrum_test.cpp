#include "light/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rf {
namespace {

constexpr double kDeg = M_PI / 180;

// A Gaussian profile exp(-d^2 / 2 sigma^2), piecewise linear in 0.01 degree steps out to 6 sigma.
Kernel gaussian(double sigma_rad) {
  Kernel k;
  k.name = "gauss";
  for (double d = 0; d <= 6 * sigma_rad; d += 0.01 * kDeg)
    k.radius_rad.push_back(d), k.intensity.push_back(std::exp(-d * d / (2 * sigma_rad * sigma_rad)));
  return k;
}

TEST(Spectrum, GaussianMatchesTheAnalyticCutoffs) {
  // Along the horizon phi is arc length, so power(v) = exp(-sigma^2 v^2): v10 = sqrt(ln 10) / sigma,
  // v50 = sqrt(ln 2) / sigma. sigma = 2 degrees: 43.47 and 23.85 -> the first integers below: 44 and 24.
  const double sigma = 2 * kDeg;
  const Spectrum s = spectrum_of(kernel_profile(gaussian(sigma), M_PI / 2, 1440));
  EXPECT_EQ(s.v10, 44);
  EXPECT_EQ(s.v50, 24);
  EXPECT_NEAR(s.d10_deg, 360.0 / 88, 1e-12);
  EXPECT_DOUBLE_EQ(s.power[0], 1);
  for (int v : {10, 30, 60})  // the sampled, piecewise-linear profile against the closed form: 1e-3 absolute
    EXPECT_NEAR(s.power[v], std::exp(-sigma * sigma * v * v), 1e-3) << v;
}

TEST(Spectrum, ADeltaNeverDropsBelowTheLevels) {
  std::vector<double> p(1440, 0);
  p[0] = 1;  // a delta: flat spectrum, never below 10%
  const Spectrum flat = spectrum_of(p);
  EXPECT_EQ(flat.v10, 0);
  EXPECT_EQ(flat.d10_deg, 0);
  for (double x : flat.power) EXPECT_NEAR(x, 1, 1e-12);
}

TEST(Spectrum, BlackProfileIsAnError) { EXPECT_THROW(spectrum_of(std::vector<double>(1440, 0)), std::exception); }

TEST(Spectrum, PhotographedLightGivesTheKernelsSpectrum) {
  // A latlong map of the wide kernel centred at theta 60, phi 40 degrees; its measured centre and cut-offs match
  // the kernel's own profile at theta 60 within one texel (0.35 degrees) and one frequency.
  const Kernel k = builtin_kernel("wide");
  Image map;
  map.width = 2048, map.height = 1024;
  map.rgb.assign(static_cast<size_t>(map.width) * map.height * 3, 0.f);
  MapLight how;
  const Vec3 c = dir_from_theta_phi(60 * kDeg, 40 * kDeg);
  TexelPart parts[2];
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      texel_parts(map, how, x, y, parts);
      const float v = static_cast<float>(k.eval(std::acos(std::min(1.0, parts[0].dir.dot(c)))));
      for (int ch = 0; ch < 3; ++ch) map.at(x, y)[ch] = v;
    }
  const MapProfile m = map_profile(map, how, 1440, 0.05);
  EXPECT_NEAR(m.theta_rad, 60 * kDeg, 0.18 * kDeg);
  EXPECT_NEAR(m.phi_rad, 40 * kDeg, 0.18 * kDeg);
  const Spectrum a = spectrum_of(m.profile), b = spectrum_of(kernel_profile(k, 60 * kDeg, 1440));
  EXPECT_NEAR(a.v10, b.v10, 1);
  EXPECT_NEAR(a.v50, b.v50, 1);
  EXPECT_EQ(m.empty_bins, 0);  // 2048 columns for 1440 bins: every bin holds a texel
}

}  // namespace
}  // namespace rf
