#include "refine/refine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

double elevation_rad(const Vec3& d) { return std::asin(std::clamp(d.z(), -1.0, 1.0)); }

TEST(Rim, BelowTheFloorMovesUpAtItsAzimuth) {
  const double lowest = 2.0 * M_PI / 180;
  for (const Vec3& start : {Vec3(0.6, -0.7, -0.2), Vec3(0.8, 0.5, 0.01), Vec3(-1, 1e-9, 0)}) {
    Vec3 c = start.normalized();
    ASSERT_TRUE(lift_above_horizon(c, lowest));
    EXPECT_NEAR(c.norm(), 1, 1e-15);
    EXPECT_NEAR(elevation_rad(c), lowest, 1e-14);
    EXPECT_NEAR(std::atan2(c.y(), c.x()), std::atan2(start.y(), start.x()), 1e-14);  // the same azimuth
  }
}

TEST(Rim, AtOrAboveTheFloorStaysBitForBit) {
  const double lowest = 2.0 * M_PI / 180;
  const Vec3 start = Vec3(0.3, 0.2, std::sin(lowest) + 1e-12).normalized();
  Vec3 c = start;
  EXPECT_FALSE(lift_above_horizon(c, lowest));
  EXPECT_EQ(c, start);
  Vec3 up(0, 0, 1);
  EXPECT_FALSE(lift_above_horizon(up, lowest));
}

// horizon (a floor of 0) is the rule refine-next had before --rim: only below the horizon, onto it, the same bits
TEST(Rim, HorizonIsTheOldRule) {
  Vec3 c = Vec3(0.6, -0.7, -0.2).normalized();
  Vec3 old = c;
  old.z() = 0;
  old.normalize();
  ASSERT_TRUE(lift_above_horizon(c, 0));
  EXPECT_EQ(c, old);
  Vec3 on(1, 0, 0);
  EXPECT_FALSE(lift_above_horizon(on, 0));
  Vec3 down(0, 0, -1);  // straight down: a finite direction on the floor, not NaN
  ASSERT_TRUE(lift_above_horizon(down, 0.1));
  EXPECT_NEAR(elevation_rad(down), 0.1, 1e-14);
  EXPECT_EQ(parse_rim("horizon"), 0);
  EXPECT_NEAR(parse_rim("half-row"), std::sqrt(3.0) / 4, 1e-16);
  EXPECT_THROW(parse_rim("ring"), Error);
}

// The half-row factor is where even charges put their lowest ring: their lowest directions' elevation over their
// median edge is sqrt(3)/4 = 0.433 (rows sqrt(3)/2 edges apart, mirrored under the horizon). Tolerance 5%: the charges
// are a lattice only locally (measured 0.435, 0.442, 0.444 at 128, 256, 512).
TEST(Rim, HalfRowIsWhereTheChargesPutTheirLowestRing) {
  for (int n : {128, 256, 512}) {
    PatternOptions o;
    o.count = n;
    const Pattern p = fixed_pattern(o);
    std::vector<int> ids(p.directions.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    const Triangulation t = triangulate(ids, p.directions, {});
    std::vector<double> edges;
    for (const auto& v : t.tris)
      for (int e = 0; e < 3; ++e)
        edges.push_back(std::acos(std::clamp(t.dirs[v[e]].dot(t.dirs[v[(e + 1) % 3]]), -1.0, 1.0)));
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    double lowest = M_PI;
    for (const Vec3& d : p.directions) lowest = std::min(lowest, elevation_rad(d));
    const double ratio = lowest / edges[edges.size() / 2];
    EXPECT_NEAR(ratio, parse_rim("half-row"), 0.05 * parse_rim("half-row")) << n << " charges";
  }
}

}  // namespace
}  // namespace rf
