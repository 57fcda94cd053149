#include "sphere/fixed_pattern.hpp"

#include <gtest/gtest.h>

namespace rf {
namespace {

// Best known Thomson-problem minima (Wales' Cambridge Cluster Database). A local minimum reached from a random
// start is within a few 1e-6 of them for these N, so 1e-4 relative leaves room only for an unconverged run.
struct Thomson {
  int n;
  double energy;
};
class ThomsonTest : public ::testing::TestWithParam<Thomson> {};

TEST_P(ThomsonTest, WholeSphereEnergyMatchesBestKnownMinimum) {
  PatternOptions opt;
  opt.mode = PatternMode::sphere;
  opt.charges = GetParam().n;
  opt.seed = 7;
  Pattern p = fixed_pattern(opt);
  EXPECT_EQ(p.charges, GetParam().n);
  EXPECT_NEAR(p.energy / GetParam().energy, 1.0, 1e-4);
  EXPECT_GE(p.energy, GetParam().energy * (1 - 1e-12));  // never below the best known minimum
}
INSTANTIATE_TEST_SUITE_P(Minima, ThomsonTest,
                         ::testing::Values(Thomson{100, 4448.350634331}, Thomson{200, 18438.842717530},
                                           Thomson{470, 104822.886324279}));

TEST(FixedPattern, SpiralModeIsTheSpiralWithItsNeighbourAngles) {
  PatternOptions opt;
  opt.mode = PatternMode::spiral;
  opt.count = 500;
  const Pattern p = fixed_pattern(opt);
  const std::vector<Vec3> s = spiral_hemisphere(500);
  ASSERT_EQ(p.directions.size(), s.size());
  for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(p.directions[i], s[i]);
  EXPECT_EQ(p.charges, 0);
  double mn = 0, mean = 0;
  nearest_neighbour_angles(s, &mn, &mean);
  EXPECT_EQ(p.min_nn_rad, mn);
  EXPECT_EQ(p.mean_nn_rad, mean);
  EXPECT_GT(p.min_nn_rad, 0.8 * p.mean_nn_rad);  // no clumps: the closest pair is near the mean spacing
}

TEST(FixedPattern, HemisphereModeGivesExactlyNAboveTheHorizon) {
  for (int n : {2, 17, 256}) {
    PatternOptions opt;
    opt.count = n;
    Pattern p = fixed_pattern(opt);
    ASSERT_EQ(static_cast<int>(p.directions.size()), n);
    EXPECT_EQ(p.charges, 2 * n);
    for (const Vec3& d : p.directions) {
      EXPECT_NEAR(d.norm(), 1.0, 1e-15);
      EXPECT_GT(d.z(), 0.0);
    }
    // The mirrored configuration's energy equals the energy of the 2n charges on the whole sphere.
    std::vector<Vec3> all = p.directions;
    for (const Vec3& d : p.directions) all.emplace_back(d.x(), d.y(), -d.z());
    EXPECT_NEAR(coulomb_energy(all) / p.energy, 1.0, 1e-12);
  }
}

TEST(FixedPattern, DeterministicForASeedAndDifferentAcrossSeeds) {
  PatternOptions opt;
  opt.count = 64;
  opt.seed = 3;
  Pattern a = fixed_pattern(opt), b = fixed_pattern(opt);
  ASSERT_EQ(a.directions.size(), b.directions.size());
  for (size_t i = 0; i < a.directions.size(); ++i) EXPECT_EQ(a.directions[i], b.directions[i]);  // bitwise
  opt.seed = 4;
  Pattern c = fixed_pattern(opt);
  EXPECT_NE(a.directions[0], c.directions[0]);
}

TEST(FixedPattern, HemisphereSpacingIsEven) {
  PatternOptions opt;
  opt.count = 256;
  Pattern p = fixed_pattern(opt);
  // An even pattern of 256 on 2 pi sr has a hexagonal spacing of about sqrt(2 pi / 256 * 2 / sqrt 3) = 0.168 rad;
  // the minimum may not fall far below the mean (random patterns would reach near 0).
  EXPECT_NEAR(p.mean_nn_rad, 0.168, 0.02);
  EXPECT_GT(p.min_nn_rad, 0.8 * p.mean_nn_rad);
}

// The ring is the charges' own: their lowest directions (those within half the ring's z of the lowest) number and sit
// as the ring does, to 5% (measured at 256: z 0.0728 against 0.0738, 38 against 39; at 512, 53 against 56: the charges'
// lowest row is a little denser than the lattice); at 1024 z 0.0365 (the charges': 0.037).
TEST(FixedPattern, HorizonRingIsTheChargesLowestRing) {
  PatternOptions opt;
  opt.count = 256;
  const Pattern p = fixed_pattern(opt);
  double lowest = 1;
  for (const Vec3& d : p.directions) lowest = std::min(lowest, d.z());
  const std::vector<Vec3> ring = horizon_ring(256);
  int in_ring = 0;
  for (const Vec3& d : p.directions) in_ring += d.z() < lowest + 0.5 * ring[0].z();
  EXPECT_NEAR(ring[0].z(), lowest, 0.05 * lowest);
  EXPECT_NEAR(static_cast<double>(ring.size()), in_ring, 0.05 * in_ring);
  for (const Vec3& d : ring) EXPECT_NEAR(d.norm(), 1, 1e-15);
  EXPECT_NEAR(horizon_ring(1024)[0].z(), 0.0365, 0.0005);
  // rounded up to a multiple of m, evenly in azimuth
  const std::vector<Vec3> r16 = horizon_ring(1024, 16);
  EXPECT_EQ(r16.size() % 16, 0u);
  EXPECT_GE(r16.size(), horizon_ring(1024).size());
  EXPECT_LT(r16.size(), horizon_ring(1024).size() + 16);
  for (size_t k = 0; k < r16.size(); ++k)
    EXPECT_NEAR(std::acos(r16[k].dot(r16[(k + 1) % r16.size()])), std::acos(r16[0].dot(r16[1])), 1e-12);
}

}  // namespace
}  // namespace rf
