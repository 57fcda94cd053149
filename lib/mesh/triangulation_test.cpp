#include "mesh/triangulation.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/locate.hpp"
#include "mesh/mesh_checks.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

Triangulation tri(const std::vector<Vec3>& d) { return triangulate(sequential_ids(d.size()), d); }

std::string error_of(const std::vector<Vec3>& d) {
  try {
    tri(d);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A regular theta x phi grid: rings of equal z are coplanar and neighbouring quads co-circular, the worst case for
// a Delaunay triangulation. Includes the zenith and a ring exactly on the horizon (z = 0).
std::vector<Vec3> grid(int rings, int per_ring) {
  std::vector<Vec3> d{Vec3(0, 0, 1)};
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < per_ring; ++k) {
      const double th = M_PI / 2 * r / rings, ph = 2 * M_PI * k / per_ring;
      Vec3 v = dir_from_theta_phi(th, ph);
      if (r == rings) v.z() = 0, v.normalize();
      d.push_back(v);
    }
  return d;
}

TEST(Triangulate, FixedPatternIsValidAndDelaunay) {
  PatternOptions o;
  o.count = 256;
  const Triangulation t = tri(fixed_pattern(o).directions);
  expect_valid_triangulation(t, true);
  EXPECT_GT(t.boundary.size(), 20u);
  // circumcentre is equidistant from the three corners
  for (size_t i = 0; i < t.tris.size(); ++i)
    for (int v : t.tris[i]) EXPECT_NEAR(angle_between(t.circumcentre[i], t.dirs[v]), t.circumradius_rad[i], 1e-12);
}

// What read_tri refuses: each way a hand edit breaks a valid triangulation (the valid ones pass in
// expect_valid_triangulation, in every test here).
TEST(Triangulate, ProblemsOfAnEditedTriangulationAreNamed) {
  const Triangulation good = tri(grid(5, 12));
  auto problem = [&](auto edit) {
    Triangulation t = good;
    edit(t);
    return triangulation_problem(t);
  };
  EXPECT_NE(problem([](Triangulation& t) { std::swap(t.tris[4][1], t.tris[4][2]); }).find("not counter-clockwise"),
            std::string::npos);
  EXPECT_NE(problem([](Triangulation& t) { t.tris.erase(t.tris.begin() + 4); }).find("a triangle is missing"),
            std::string::npos);
  EXPECT_NE(problem([](Triangulation& t) { t.tris.push_back(t.tris[4]); }).find("same orientation"), std::string::npos);
  EXPECT_NE(problem([](Triangulation& t) { t.boundary.pop_back(); }), "");
  EXPECT_NE(problem([](Triangulation& t) {
              t.dirs.push_back(Vec3(0, 0, 1));
              t.ids.push_back(999);
            }).find("direction 999 is in no triangle"),
            std::string::npos);
}

TEST(Triangulate, RegularGridWithZenithAndHorizon) {
  const auto d = grid(9, 36);
  const Triangulation t = tri(d);
  expect_valid_triangulation(t, true);
  // The horizon ring closes the hemisphere: T covers 2 pi exactly and the boundary is the 36 horizon points.
  EXPECT_NEAR(covered_solid_angle(t), 2 * M_PI, 1e-10);
  EXPECT_EQ(t.boundary.size(), 36u);
  for (size_t k = 1; k < t.boundary.size(); ++k)
    EXPECT_LT(phi_of(t.dirs[t.boundary[k - 1]]), phi_of(t.dirs[t.boundary[k]]));
  EXPECT_EQ(t.one_rings[0].size(), 36u);  // the zenith joins the whole first ring
}

TEST(Triangulate, TenThousandAndMoreDirections) {
  const auto d = spiral_hemisphere(12000);
  const Triangulation t = tri(d);
  expect_valid_triangulation(t, false);
  EXPECT_EQ(t.dirs.size(), 12000u);
  // T stops at the boundary polygon; the band under it is thinner than the spacing (~0.023 rad here), < 1% of 2 pi.
  EXPECT_LT(covered_solid_angle(t), 2 * M_PI);
  EXPECT_GT(covered_solid_angle(t), 2 * M_PI * 0.99);
}

TEST(Triangulate, SmallCapAwayFromTheZenith) {
  std::vector<Vec3> d;
  const Vec3 c = dir_from_theta_phi(M_PI / 4, 1.0);
  for (const Vec3& s : spiral_hemisphere(60)) {
    // squeeze the hemisphere spiral into a 15 degree cap around c
    const double th = theta_of(s) / (M_PI / 2) * (15 * M_PI / 180), ph = phi_of(s);
    const Vec3 local = dir_from_theta_phi(th, ph);
    const Vec3 e1 = Vec3(0, 0, 1).cross(c).normalized(), e2 = c.cross(e1);
    d.push_back((local.x() * e1 + local.y() * e2 + local.z() * c).normalized());
  }
  const Triangulation t = tri(d);
  expect_valid_triangulation(t, true);
  EXPECT_LT(covered_solid_angle(t), 0.3);
}

TEST(Triangulate, RejectsNearDuplicatesNamingBoth) {
  auto d = spiral_hemisphere(100);
  for (double sep : {1e-6, 1e-13}) {
    auto dd = d;
    dd.push_back((d[40] + sep * d[40].cross(Vec3(0, 0, 1)).normalized()).normalized());
    const std::string e = error_of(dd);
    EXPECT_NE(e.find("ids 40 and 100"), std::string::npos) << e;
    EXPECT_NE(e.find("remove one"), std::string::npos) << e;
  }
  // Just above the threshold both are kept.
  auto ok = d;
  ok.push_back((d[40] + 1e-4 * d[40].cross(Vec3(0, 0, 1)).normalized()).normalized());
  EXPECT_EQ(error_of(ok), "");
}

TEST(Triangulate, RejectsDegenerateInput) {
  EXPECT_NE(error_of({Vec3(0, 0, 1), Vec3(1, 0, 0)}).find("at least 3"), std::string::npos);
  // below the horizon
  auto below = spiral_hemisphere(50);
  below.push_back(dir_from_theta_phi(100 * M_PI / 180, 0));
  EXPECT_NE(error_of(below).find("below the horizon"), std::string::npos) << error_of(below);
  // one great circle through the zenith (coplanar with the guardian)
  std::vector<Vec3> meridian;
  for (int k = 0; k <= 10; ++k) meridian.push_back(dir_from_theta_phi(-M_PI / 2 + M_PI * k / 10, 0).normalized());
  for (auto& v : meridian) v = Vec3(v.x(), 0, std::abs(v.z())).normalized();
  EXPECT_NE(error_of(meridian).find("great circle"), std::string::npos) << error_of(meridian);
  // one tilted great circle (not through the zenith)
  std::vector<Vec3> tilted;
  const Vec3 n = dir_from_theta_phi(0.6, 0.3);
  const Vec3 e1 = n.cross(Vec3(0, 0, 1)).normalized(), e2 = n.cross(e1).normalized();
  for (int k = 0; k < 24; ++k) {
    Vec3 v = std::cos(2 * M_PI * k / 24) * e1 + std::sin(2 * M_PI * k / 24) * e2;
    if (v.z() >= 0) tilted.push_back(v);
  }
  EXPECT_NE(error_of(tilted).find("great circle"), std::string::npos) << error_of(tilted);
  // the horizon itself
  std::vector<Vec3> horizon;
  for (int k = 0; k < 12; ++k) horizon.push_back(Vec3(std::cos(k * M_PI / 6), std::sin(k * M_PI / 6), 0));
  EXPECT_NE(error_of(horizon), "");
}

TEST(Triangulate, DeterministicOrderIndependentOfInputOrder) {
  auto d = spiral_hemisphere(200);
  const Triangulation a = tri(d);
  std::vector<int> ids = sequential_ids(d.size());
  std::reverse(d.begin(), d.end());
  std::reverse(ids.begin(), ids.end());
  const Triangulation b = triangulate(ids, d);
  std::set<std::array<int, 3>> ta, tb;
  for (auto tr : a.tris) {
    for (int& v : tr) v = a.ids[v];
    std::rotate(tr.begin(), std::min_element(tr.begin(), tr.end()), tr.end());
    ta.insert(tr);
  }
  for (auto tr : b.tris) {
    for (int& v : tr) v = b.ids[v];
    std::rotate(tr.begin(), std::min_element(tr.begin(), tr.end()), tr.end());
    tb.insert(tr);
  }
  EXPECT_EQ(ta, tb);
}

TEST(Locator, AgreesWithBruteForce) {
  for (const auto& d : {spiral_hemisphere(300), grid(9, 36)}) {
    const Triangulation t = tri(d);
    const Locator loc(t);
    uint64_t s = 12345;
    auto u = [&] {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return (s >> 11) * 0x1p-53;
    };
    for (int q = 0; q < 20000; ++q) {
      const Vec3 v = dir_from_theta_phi(std::acos(u()), 2 * M_PI * u());
      const int a = loc.find(v), b = loc.find_brute_force(v);
      if (a != b) {  // allowed only on a shared edge: both must hold it
        ASSERT_GE(a, 0);
        ASSERT_GE(b, 0);
        EXPECT_TRUE(loc.contains(a, v) && loc.contains(b, v));
      }
    }
    for (size_t i = 0; i < d.size(); ++i) EXPECT_GE(loc.find(t.dirs[i]), 0) << "vertex " << i;
    EXPECT_GE(loc.find(Vec3(0, 0, 1)), 0);
  }
}

}  // namespace
}  // namespace rf
