#include "light/target.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "image/exr.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

Triangulation field(int n) {
  const auto d = spiral_hemisphere(n);
  std::vector<int> ids(d.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i) + 1000;  // ids need not be indices
  return triangulate(ids, d);
}

Image latlong(int w, int h, const std::function<Rgb(const Vec3&)>& f) {
  Image img;
  img.width = w, img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  MapLight how;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      TexelPart p[2];
      texel_parts(img, how, x, y, p);
      const Rgb v = f(p[0].dir);
      for (int c = 0; c < 3; ++c) img.at(x, y)[c] = static_cast<float>(v[c]);
    }
  return img;
}

TEST(TargetLight, ConstantMapIntegratesToTwoPiAboveAndBelow) {
  const Triangulation t = field(300);
  const Locator loc(t);
  // Odd height: the middle row straddles the horizon and is split there.
  for (int h : {64, 65}) {
    const Image map = latlong(2 * h, h, [](const Vec3&) { return Rgb{{1, 2, 3}}; });
    const LightWeights w = weights_for_map(loc, Scheme::solid_angle, map, MapLight{});
    EXPECT_NEAR(w.solid_angle_upper, 2 * M_PI, 1e-12);
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (const Rgb& k : w.k) {
        EXPECT_GE(k[c], 0.0);
        sum += k[c];
      }
      EXPECT_NEAR(sum, 2 * M_PI * (c + 1), 1e-12 * 2 * M_PI * (c + 1));
      EXPECT_NEAR(w.upper[c], 2 * M_PI * (c + 1), 1e-11);
      EXPECT_NEAR(w.dropped[c], 2 * M_PI * (c + 1), 1e-11);
    }
  }
}

TEST(TargetLight, MatchesBruteForceIntegration) {
  const Triangulation t = field(200);
  const Locator loc(t);
  // A smooth light with colour and azimuth dependence, rotated by 30 degrees.
  auto L = [](const Vec3& d) { return Rgb{{1 + d.x(), 0.5 + d.z() * d.z(), std::max(0.0, d.y())}}; };
  const Image map = latlong(256, 128, L);
  MapLight how;
  how.rotate_rad = M_PI / 6;
  how.scale = 2;
  for (Scheme s : {Scheme::solid_angle, Scheme::planar}) {
    const LightWeights w = weights_for_map(loc, s, map, how);
    // Independent sum: every texel, brute-force location, the definition of lambda.
    std::vector<Rgb> ref(t.dirs.size(), Rgb{{0, 0, 0}});
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) {
        TexelPart p[2];
        const int np = texel_parts(map, how, x, y, p);
        for (int k = 0; k < np; ++k) {
          const Vec3 d(std::cos(M_PI / 6) * p[k].dir.x() - std::sin(M_PI / 6) * p[k].dir.y(),
                       std::sin(M_PI / 6) * p[k].dir.x() + std::cos(M_PI / 6) * p[k].dir.y(), p[k].dir.z());
          if (d.z() < 0) continue;
          const int tri = loc.find_brute_force(d);
          const Lambda l = tri >= 0 ? lambda_in_triangle(t, tri, d, s) : lambda_on_arc(t, d);
          for (int c = 0; c < 3; ++c)
            if (l.v[c] >= 0)
              for (int ch = 0; ch < 3; ++ch) ref[l.v[c]][ch] += l.w[c] * 2 * map.at(x, y)[ch] * p[k].solid_angle;
        }
      }
    for (size_t i = 0; i < ref.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(w.k[i][c], ref[i][c], 1e-12);
  }
}

TEST(TargetLight, CosineLobeIntegratesToPi) {
  const Triangulation t = field(256);
  const Locator loc(t);
  const Image map = latlong(1024, 512, [](const Vec3& d) { return Rgb{{std::max(0.0, d.z()), 0, 0}}; });
  const LightWeights w = weights_for_map(loc, Scheme::solid_angle, map, MapLight{});
  double sum = 0;
  for (const Rgb& k : w.k) sum += k[0];
  EXPECT_NEAR(sum, M_PI, 2e-5);  // midpoint rule on 512 rows: error ~ (pi/512)^2 / 24 relative to the integral
}

TEST(TargetLight, AngularAndFisheyeCoverTheirSolidAngles) {
  const Triangulation t = field(100);
  const Locator loc(t);
  Image img;
  img.width = img.height = 512;
  img.rgb.assign(512 * 512 * 3, 1.f);
  MapLight how;
  how.projection = Projection::angular;
  LightWeights w = weights_for_map(loc, Scheme::solid_angle, img, how);
  // Pixels whose centre is in the disc: the disc edge makes this a 1/N-accurate sum, N = 512.
  EXPECT_NEAR(w.solid_angle_upper, 2 * M_PI, 2 * M_PI * 5e-3);
  EXPECT_NEAR(w.upper[0] + w.dropped[0], 4 * M_PI, 4 * M_PI * 5e-3);
  how.projection = Projection::fisheye;
  how.lens.radius = 200;  // the image holds more than 180 degrees: the rest is below the horizon
  w = weights_for_map(loc, Scheme::solid_angle, img, how);
  EXPECT_NEAR(w.solid_angle_upper, 2 * M_PI, 2 * M_PI * 5e-3);
  EXPECT_GT(w.dropped[0], 0.0);
  // Image centre of the fisheye is the zenith; image top edge toward +y.
  TexelPart p[2];
  texel_parts(img, how, 256, 256, p);
  EXPECT_GT(p[0].dir.z(), 0.9999);
  texel_parts(img, how, 256, 56, p);
  EXPECT_NEAR(p[0].dir.y(), 1.0, 1e-4);
  how.projection = Projection::angular;
  texel_parts(img, how, 256, 256, p);
  EXPECT_GT(p[0].dir.x(), 0.9999);  // angular-map centre looks along +x
}

TEST(TargetLight, DirectionalLights) {
  const Triangulation t = field(100);
  const Locator loc(t);
  const std::vector<DirectionalLight> lights{{t.dirs[7], {{1, 2, 3}}}, {dir_from_theta_phi(2.0, 0), {{5, 5, 5}}}};
  const LightWeights w = weights_for_lights(loc, Scheme::solid_angle, lights);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(w.k[7][c], c + 1.0, 1e-12);  // a light on a vertex lands on it alone
  EXPECT_EQ(w.dropped[0], 5);
}

TEST(TargetLight, LatlongFollowsBlendersConvention) {
  Image img;
  img.width = 8, img.height = 4;
  img.rgb.assign(8 * 4 * 3, 0.f);
  TexelPart p[2];
  texel_parts(img, MapLight{}, 3, 0, p);  // just left of the centre column, top row
  EXPECT_GT(p[0].dir.z(), 0.9);
  texel_parts(img, MapLight{}, 3, 1, p);
  EXPECT_GT(p[0].dir.x(), 0.5);  // centre looks along +x
  EXPECT_GT(p[0].dir.y(), 0.0);  // left of the centre is +y: phi grows to the left
}

}  // namespace
}  // namespace rf

namespace rf {
namespace {

// The light over each triangle: a constant map gives every triangle about its solid angle (texel centres decide,
// so within the texels along its edges) and the whole upper hemisphere in all (the band under the boundary goes to
// the boundary edges' triangles); a map lit on one side lights only the triangles on that side.
TEST(TargetLight, LightPerTriangle) {
  const Triangulation t = field(300);
  const Locator loc(t);
  const Image one = latlong(1024, 512, [](const Vec3&) { return Rgb{{1, 1, 1}}; });
  const std::vector<double> w = light_per_triangle(loc, one, MapLight{});
  ASSERT_EQ(w.size(), t.tris.size());
  double sum = 0, worst = 0;
  std::vector<char> on_boundary(t.dirs.size(), 0);
  for (int v : t.boundary) on_boundary[v] = 1;
  for (size_t k = 0; k < w.size(); ++k) {
    sum += w[k];
    const auto& v = t.tris[k];
    if (on_boundary[v[0]] || on_boundary[v[1]] || on_boundary[v[2]]) continue;
    const double omega = solid_angle(t.dirs[v[0]], t.dirs[v[1]], t.dirs[v[2]]);
    worst = std::max(worst, std::abs(w[k] - omega) / omega);
  }
  EXPECT_NEAR(sum, 2 * M_PI, 1e-9);  // every texel above the horizon goes to one triangle
  EXPECT_LT(worst, 0.05);            // 0.35 degree texels against triangles of about 8 degrees: measured 1.4%
  const Image east = latlong(1024, 512, [](const Vec3& d) { return Rgb{{d.y() > 0 ? 1.0 : 0.0, 0, 0}}; });
  const std::vector<double> e = light_per_triangle(loc, east, MapLight{});
  for (size_t k = 0; k < e.size(); ++k) {
    const auto& v = t.tris[k];
    if (t.dirs[v[0]].y() < 0 && t.dirs[v[1]].y() < 0 && t.dirs[v[2]].y() < 0) {
      EXPECT_EQ(e[k], 0.0);
    }
    if (t.dirs[v[0]].y() > 0 && t.dirs[v[1]].y() > 0 && t.dirs[v[2]].y() > 0) {
      EXPECT_GT(e[k], 0.0);
    }
  }
}

TEST(TargetLight, LightsPerTriangleIsEachMapAtEachAngleInOrder) {
  const Triangulation t = field(200);
  const Locator loc(t);
  // two real EXR files, each read once; light i is map i / 3 at angle i % 3, as light_per_triangle computes it
  const Image east = latlong(256, 128, [](const Vec3& d) { return Rgb{{d.y() > 0 ? 1.0 : 0.0, 0, 0}}; });
  const Image high = latlong(256, 128, [](const Vec3& d) { return Rgb{{0, 2 * d.z() * d.z(), 0}}; });
  const std::string dir = ::testing::TempDir(), a = dir + "/lights_east.exr", b = dir + "/lights_high.exr";
  write_exr(a, east, PixelFormat::float32);
  write_exr(b, high, PixelFormat::float32);
  const std::vector<double> angles{0, M_PI / 2, M_PI};
  const auto all = lights_per_triangle(loc, {a, b}, angles, Projection::latlong);
  ASSERT_EQ(all.size(), 6u);
  for (size_t i = 0; i < all.size(); ++i) {
    MapLight how;
    how.rotate_rad = angles[i % 3];
    EXPECT_EQ(all[i], light_per_triangle(loc, i < 3 ? east : high, how)) << "light " << i;
  }
  EXPECT_NE(all[0], all[2]);  // the half turn moves the east half to the west
  // a missing map is an error naming it
  try {
    lights_per_triangle(loc, {a, dir + "/none.exr"}, angles, Projection::latlong);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.exr"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rf
