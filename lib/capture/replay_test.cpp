#include "capture/replay.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rf {
namespace {

// A source of six directions on a ring at theta = 60 degrees, 60 degrees apart, ids 10..15.
DenseSource ring() {
  DenseSource s;
  s.root = "ring";
  for (int k = 0; k < 6; ++k) {
    s.ids.push_back(10 + k);
    s.dirs.push_back(dir_from_theta_phi(M_PI / 3, k * M_PI / 3));
  }
  return s;
}

DirectionSet requests(const std::vector<double>& phis_deg) {
  DirectionSet set;
  for (size_t i = 0; i < phis_deg.size(); ++i) {
    set.ids.push_back(static_cast<int>(i));
    set.dirs.push_back(dir_from_theta_phi(M_PI / 3, phis_deg[i] * M_PI / 180));
  }
  return set;
}

TEST(Replay, EachRequestTakesTheNearestEntryNoEarlierRequestTook) {
  // 5 and 10 degrees both nearest entry 0 (phi 0): the second takes the next nearest, entry 1 (phi 60)
  const std::vector<int> a = answer_requests(ring(), requests({5, 10, 200}), {}, "set.json");
  EXPECT_EQ(a, (std::vector<int>{0, 1, 3}));
}

TEST(Replay, ADirectionNamingItsSourceEntryGetsItFirst) {
  DirectionSet set = requests({5, 0});
  set.source_ids = {-1, 10};  // the second names entry 0 (id 10) at its own direction
  EXPECT_EQ(answer_requests(ring(), set, {}, "set.json"), (std::vector<int>{1, 0}));
  set.source_ids = {10, 10};
  set.dirs[0] = ring().dirs[0];
  EXPECT_THROW(answer_requests(ring(), set, {}, "set.json"), Error);  // one entry, two directions
  set.source_ids = {-1, 99};
  EXPECT_THROW(answer_requests(ring(), set, {}, "set.json"), Error);  // not in the source
}

TEST(Replay, OnlyTheAllowedEntriesAnswerAndEachOnce) {
  const std::vector<char> allowed{0, 1, 0, 0, 0, 1};  // phi 60 and 300
  EXPECT_EQ(answer_requests(ring(), requests({0, 0}), allowed, "s"), (std::vector<int>{1, 5}));
  EXPECT_THROW(answer_requests(ring(), requests({0, 0, 0}), allowed, "s"), Error);  // three asked, two there
}

TEST(Replay, TheReferenceDrawIsSeededSortedAndOfTheAskedSize) {
  DenseSource s;
  for (int k = 0; k < 100; ++k) s.ids.push_back(k), s.dirs.push_back(dir_from_theta_phi(0.5, k * 0.06));
  const std::vector<int> a = draw_reference(s, 0.3, 7), b = draw_reference(s, 0.3, 7), c = draw_reference(s, 0.3, 8);
  EXPECT_EQ(a.size(), 30u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  std::vector<int> u = a;
  EXPECT_EQ(std::unique(u.begin(), u.end()), u.end());  // no entry twice
  EXPECT_TRUE(draw_reference(s, 0, 7).empty());
}

TEST(Replay, TheSpacingIsTheMedianNearestNeighbourAngle) {
  const DenseSource s = ring();  // every entry's nearest neighbour is the next on the ring
  EXPECT_NEAR(median_nearest_angle_rad(s.dirs), angle_between(s.dirs[0], s.dirs[1]), 1e-12);
}

}  // namespace
}  // namespace rf
