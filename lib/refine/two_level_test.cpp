#include "refine/two_level.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

struct Field {
  Triangulation tri;
  std::vector<std::array<double, 3>> narrow, wide;
  std::vector<char> is_wide;
};

Field field() {
  PatternOptions o;
  o.count = 24;
  const Pattern p = fixed_pattern(o);
  std::vector<int> ids;
  for (size_t i = 0; i < p.directions.size(); ++i) ids.push_back(static_cast<int>(i));
  Field f{triangulate(ids, p.directions, {}), {}, {}, {}};
  for (size_t i = 0; i < p.directions.size(); ++i) {
    f.narrow.push_back({1.0 + i, 2.0 + 0.5 * i, 3.0});
    f.wide.push_back({4.0 + (i % 3), 0.5, i % 5 == 0 ? 0.0 : 2.0});  // a black channel: its factor is 1
    f.is_wide.push_back(i % 4 == 0);
  }
  return f;
}

TEST(TwoLevel, LocalScalesAreEachWideImagesOwnAndTheNarrowOnesStayOne) {
  const Field f = field();
  const auto s = two_level_scales(f.tri, f.narrow, f.wide, f.is_wide, WideScale::local);
  for (size_t i = 0; i < f.is_wide.size(); ++i) {
    if (!f.is_wide[i]) {
      EXPECT_EQ(s[i], (std::array<double, 3>{1, 1, 1}));
      continue;
    }
    // the mean over i and its one-ring of the narrow sums, over the wide image's sum (computed here)
    std::array<double, 3> mean = f.narrow[i];
    for (int k : f.tri.one_rings[i])
      for (int c = 0; c < 3; ++c) mean[c] += f.narrow[k][c];
    for (int c = 0; c < 3; ++c) {
      const double want = f.wide[i][c] > 0 ? mean[c] / (1.0 + f.tri.one_rings[i].size()) / f.wide[i][c] : 1.0;
      EXPECT_NEAR(s[i][c], want, 1e-15 * want) << i << " " << c;
    }
  }
}

TEST(TwoLevel, GlobalIsOneFactorForAllTheWeightedMeanOfTheLocalOnes) {
  const Field f = field();
  const auto local = two_level_scales(f.tri, f.narrow, f.wide, f.is_wide, WideScale::local);
  const auto global = two_level_scales(f.tri, f.narrow, f.wide, f.is_wide, WideScale::global);
  for (int c = 0; c < 3; ++c) {
    double num = 0, den = 0;
    for (size_t i = 0; i < f.is_wide.size(); ++i)
      if (f.is_wide[i]) num += local[i][c] * f.wide[i][c], den += f.wide[i][c];
    for (size_t i = 0; i < f.is_wide.size(); ++i)
      EXPECT_DOUBLE_EQ(global[i][c], f.is_wide[i] ? (den > 0 ? num / den : 1) : 1);
  }
  for (const auto& s : two_level_scales(f.tri, f.narrow, f.wide, f.is_wide, WideScale::none))
    EXPECT_EQ(s, (std::array<double, 3>{1, 1, 1}));
  EXPECT_THROW(parse_wide_scale("loud"), Error);
}

}  // namespace
}  // namespace rf
