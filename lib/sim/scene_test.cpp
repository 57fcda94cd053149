#include "sim/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "light/interpolation.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

TEST(Kernel, SamplesHaveUnitPowerAndStayInTheSupport) {
  for (const char* name : {"narrow", "wide"}) {
    const Kernel k = builtin_kernel(name);
    const Vec3 c = dir_from_theta_phi(0.7, 1.1);
    const auto s = sample_kernel(k, c, 6);
    double sum = 0;
    Vec3 mean(0, 0, 0);
    for (const auto& x : s) {
      sum += x.weight;
      mean += x.weight * x.dir;
      EXPECT_LE(angle_between(x.dir, c), k.support_rad() + 1e-12);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_LT(angle_between(mean.normalized(), c), 1e-3);  // symmetric about its centre
  }
  // The narrow kernel is about 8 degrees across at half power, the wide one 9 (with a smooth tail to 18).
  EXPECT_NEAR(builtin_kernel("narrow").eval(3.5 * M_PI / 180), 0.57, 0.01);
  EXPECT_NEAR(builtin_kernel("wide").eval(4.5 * M_PI / 180), 0.5, 1e-9);
  EXPECT_NEAR(builtin_kernel("wide").support_rad(), 2 * builtin_kernel("narrow").support_rad(), 1e-12);
}

TEST(Render, DiffuseSphereMatchesLambert) {
  const Scene s = make_scene("diffuse-sphere");
  RenderOptions o;
  o.width = o.height = 65;
  const Camera cam;
  const Vec3 l = cam.to_camera.normalized();  // light from the camera: the centre pixel faces it
  const Image img = render(s, cam, builtin_kernel("narrow"), l, o);
  // Lambert: albedo / pi * integral of K cos = 0.7 / pi * E[cos d] (E[cos d] > 0.999 within 4.5 degrees)
  EXPECT_NEAR(img.at(32, 32)[0], 0.7 / M_PI, 0.7 / M_PI * 2e-3);
  EXPECT_EQ(img.at(0, 0)[0], 0.f);  // background is black (the dark tent)
}

TEST(Render, LightBehindTheObjectLeavesItDarkAndTheEmptySceneIsBlack) {
  RenderOptions o;
  o.width = o.height = 16;
  const Camera cam;
  const Vec3 behind(-cam.to_camera.x(), -cam.to_camera.y(), 0.05);
  const Image img = render(make_scene("diffuse-sphere"), cam, builtin_kernel("wide"), behind.normalized(), o);
  EXPECT_LT(img.at(8, 8)[0], 1e-6f);
  const Image e = render(make_scene("empty"), cam, builtin_kernel("wide"), Vec3(0, 0, 1), o);
  EXPECT_EQ(*std::max_element(e.rgb.begin(), e.rgb.end()), 0.f);
}

// Fig. 3-4 of the paper: a point light turning about the vertical axis, relit from fields of n = 256 and 1025
// directions, narrow and wide kernels. Measure the flicker of the brightest highlight on the bottle over the
// sweep, as the mean of |relit peak / true peak - 1| (the true peak comes from rendering the light directly: a
// continuous highlight keeps its brightness as it moves, a broken one fades between sample directions), and the
// relative squared error of the relit frames.
struct Sweep {
  double flicker, rel_error;
};
Sweep sweep(int n, const char* kernel_name) {
  const Scene scene = make_scene("bottle");
  const Kernel kernel = builtin_kernel(kernel_name);
  const Camera cam;
  RenderOptions o;
  o.width = o.height = 40;
  PatternOptions po;
  po.count = n;
  const auto dirs = fixed_pattern(po).directions;
  std::vector<int> ids(dirs.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  const Triangulation t = triangulate(ids, dirs);
  const Locator loc(t);
  std::vector<Image> field(dirs.size());
  std::vector<double> peaks;
  double err = 0, ref = 0;
  for (int step = 0; step <= 60; ++step) {
    const Vec3 d = dir_from_theta_phi(50 * M_PI / 180, (-15 + 0.5 * step) * M_PI / 180);
    const Lambda l = lambda_at(loc, d, Scheme::solid_angle);
    std::vector<float> relit(o.width * o.height * 3, 0.f);
    for (int c = 0; c < 3; ++c) {
      if (l.v[c] < 0) continue;
      Image& img = field[l.v[c]];
      if (img.rgb.empty()) img = render(scene, cam, kernel, dirs[l.v[c]], o);
      for (size_t i = 0; i < relit.size(); ++i) relit[i] += static_cast<float>(l.w[c]) * img.rgb[i];
    }
    const Image truth = render(scene, cam, kernel, d, o);
    double peak = 0, true_peak = 0;
    for (size_t i = 0; i < relit.size(); ++i) {
      peak = std::max(peak, static_cast<double>(relit[i]));
      true_peak = std::max(true_peak, static_cast<double>(truth.rgb[i]));
      err += (relit[i] - truth.rgb[i]) * (relit[i] - truth.rgb[i]);
      ref += truth.rgb[i] * truth.rgb[i];
    }
    peaks.push_back(std::abs(peak / true_peak - 1));
  }
  double mean = 0;
  for (double p : peaks) mean += p / peaks.size();
  return {mean, err / ref};
}

TEST(Effects, NarrowHighlightsBreakAt256AndJoinAt1025WideOnesDoNot) {
  const Sweep n256 = sweep(256, "narrow"), w256 = sweep(256, "wide"), n1025 = sweep(1025, "narrow");
  std::printf(
      "      highlight loss over a 30 degree sweep: narrow n=256 %.2f, wide n=256 %.2f, narrow n=1025 %.2f\n"
      "      relative squared error against direct renders:  %.3f, %.3f, %.3f\n",
      n256.flicker, w256.flicker, n1025.flicker, n256.rel_error, w256.rel_error, n1025.rel_error);
  EXPECT_GT(n256.flicker, 2 * w256.flicker);     // broken highlights with the narrow kernel at 256 directions
  EXPECT_LT(n1025.flicker, 0.6 * n256.flicker);  // more continuous at 1025
  EXPECT_LT(w256.rel_error, n256.rel_error);
  EXPECT_LT(n1025.rel_error, n256.rel_error);
}

}  // namespace
}  // namespace rf
