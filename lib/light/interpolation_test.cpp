#include "light/interpolation.hpp"

#include <gtest/gtest.h>

#include <map>

#include "mesh/mesh_checks.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

struct Field {
  Triangulation t;
  Field(const std::vector<Vec3>& d) : t(triangulate(sequential_ids(d.size()), d)) {}
};

const Triangulation& pattern256() {
  static Field f([] {
    PatternOptions o;
    o.count = 256;
    return fixed_pattern(o).directions;
  }());
  return f.t;
}

uint64_t lcg = 99;
double uniform() {
  lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
  return (lcg >> 11) * 0x1p-53;
}

void expect_partition(const Lambda& l) {
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(l.w[c], 0.0);
    sum += l.w[c];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(Lambda, PartitionOfUnityNonNegativeAndBruteForceAgreement) {
  const Triangulation& t = pattern256();
  const Locator loc(t);
  for (Scheme s : {Scheme::solid_angle, Scheme::planar}) {
    for (int q = 0; q < 5000; ++q) {
      const Vec3 d = dir_from_theta_phi(std::acos(uniform()), 2 * M_PI * uniform());
      const Lambda l = lambda_at(loc, d, s);
      expect_partition(l);
      const int bf = loc.find_brute_force(d);
      EXPECT_EQ(l.triangle >= 0, bf >= 0);
      if (bf >= 0) {
        // Independently: the brute-force triangle's weights, straight from the definition (Eq. 11).
        const auto& v = t.tris[bf];
        const Vec3 &a = t.dirs[v[0]], &b = t.dirs[v[1]], &c = t.dirs[v[2]];
        const double S = solid_angle(a, b, c);
        std::map<int, double> ref;
        if (s == Scheme::solid_angle) {
          ref[v[0]] = solid_angle(d, b, c) / S, ref[v[1]] = solid_angle(a, d, c) / S,
          ref[v[2]] = solid_angle(a, b, d) / S;
        } else {
          const double D = a.dot(b.cross(c));
          ref[v[0]] = d.dot(b.cross(c)) / D, ref[v[1]] = a.dot(d.cross(c)) / D, ref[v[2]] = a.dot(b.cross(d)) / D;
          const double sum = ref[v[0]] + ref[v[1]] + ref[v[2]];
          for (auto& [k, w] : ref) w /= sum;
        }
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(l.w[k], ref[l.v[k]], 1e-12);
      }
    }
  }
}

TEST(Lambda, OneAtEveryVertexZeroElsewhere) {
  const Triangulation& t = pattern256();
  const Locator loc(t);
  for (Scheme s : {Scheme::solid_angle, Scheme::planar})
    for (size_t i = 0; i < t.dirs.size(); ++i) {
      const Lambda l = lambda_at(loc, t.dirs[i], s);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(l.w[c], l.v[c] == static_cast<int>(i) ? 1.0 : 0.0, 1e-12);
    }
}

TEST(Lambda, OnEdgesTheOppositeCornerHasNoWeight) {
  const Triangulation& t = pattern256();
  const Locator loc(t);
  for (Scheme s : {Scheme::solid_angle, Scheme::planar})
    for (const auto& tri : t.tris) {
      const Vec3 m = (t.dirs[tri[0]] + 0.3 * (t.dirs[tri[1]] - t.dirs[tri[0]])).normalized();
      const Lambda l = lambda_at(loc, m, s);
      expect_partition(l);
      for (int c = 0; c < 3; ++c)
        if (l.v[c] != tri[0] && l.v[c] != tri[1]) {
          EXPECT_NEAR(l.w[c], 0.0, 1e-12);
        }
    }
}

TEST(Lambda, ZenithAndHorizonAndWrapAround) {
  const Triangulation& t = pattern256();
  const Locator loc(t);
  expect_partition(lambda_at(loc, Vec3(0, 0, 1), Scheme::solid_angle));
  EXPECT_GE(lambda_at(loc, Vec3(0, 0, 1), Scheme::solid_angle).triangle, 0);
  // On the horizon, outside T: the arc between the boundary vertices around phi (Eq. 12-13).
  for (int k = 0; k < 3600; ++k) {
    const double phi = 2 * M_PI * k / 3600;
    const Lambda l = lambda_at(loc, dir_from_theta_phi(M_PI / 2, phi), Scheme::solid_angle);
    EXPECT_EQ(l.triangle, -1);
    expect_partition(l);
  }
  // At a boundary vertex's own azimuth the arc gives it all the weight; across phi = 0 the weights wrap.
  const int first = t.boundary.front(), last = t.boundary.back();
  const Lambda at_first = lambda_on_arc(t, dir_from_theta_phi(M_PI / 2, phi_of(t.dirs[first])));
  EXPECT_EQ(at_first.v[0], first);
  EXPECT_NEAR(at_first.w[0], 1.0, 1e-12);
  const Lambda wrap = lambda_on_arc(t, dir_from_theta_phi(M_PI / 2, 1e-9));
  EXPECT_EQ(wrap.v[0], last);
  EXPECT_EQ(wrap.v[1], first);
  const double span = phi_of(t.dirs[first]) + 2 * M_PI - phi_of(t.dirs[last]);
  EXPECT_NEAR(wrap.w[1], (2 * M_PI + 1e-9 - phi_of(t.dirs[last])) / span, 1e-9);
}

// The paper asks for C0 weights, but solid-angle ratios depend on the third corner: measure the jump across every
// shared edge, and show the planar scheme is continuous.
TEST(Lambda, ContinuityAcrossSharedEdges) {
  const Triangulation& t = pattern256();
  std::map<std::pair<int, int>, std::vector<int>> edge_tris;
  for (size_t i = 0; i < t.tris.size(); ++i)
    for (int e = 0; e < 3; ++e) {
      int a = t.tris[i][e], b = t.tris[i][(e + 1) % 3];
      edge_tris[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(i));
    }
  double worst[2] = {0, 0}, worst_edge_deg = 0;
  for (const auto& [e, ts] : edge_tris) {
    if (ts.size() != 2) continue;
    for (double f : {0.25, 0.5, 0.75}) {
      const Vec3 d = ((1 - f) * t.dirs[e.first] + f * t.dirs[e.second]).normalized();
      for (int si = 0; si < 2; ++si) {
        const Scheme s = si == 0 ? Scheme::solid_angle : Scheme::planar;
        const Lambda l1 = lambda_in_triangle(t, ts[0], d, s), l2 = lambda_in_triangle(t, ts[1], d, s);
        auto weight_of = [](const Lambda& l, int v) {
          for (int c = 0; c < 3; ++c)
            if (l.v[c] == v) return l.w[c];
          return 0.0;
        };
        const double jump = std::abs(weight_of(l1, e.first) - weight_of(l2, e.first));
        if (jump > worst[si]) {
          worst[si] = jump;
          if (si == 0) worst_edge_deg = angle_between(t.dirs[e.first], t.dirs[e.second]) * 180 / M_PI;
        }
      }
    }
  }
  std::printf("      weight jump across shared edges, n = 256: solid-angle %.3g (on a %.1f deg edge), planar %.3g\n",
              worst[0], worst_edge_deg, worst[1]);
  // Solid-angle jump: second order in the edge length; about 1e-4 on 5-6 degree edges, and here edges are ~9 deg.
  EXPECT_GT(worst[0], 1e-6);  // it is really there
  EXPECT_LT(worst[0], 2e-3);
  EXPECT_LT(worst[1], 1e-13);
}

}  // namespace
}  // namespace rf
