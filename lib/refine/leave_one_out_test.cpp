#include "refine/leave_one_out.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "mesh/locate.hpp"
#include "mesh/mesh_checks.hpp"
#include "sphere/fixed_pattern.hpp"

namespace rf {
namespace {

// lambda at w_i by brute force: the whole set without i triangulated again (Qhull), then located as weights does.
std::map<int, double> brute_force(const Triangulation& t, int i, Scheme scheme) {
  std::vector<int> ids;
  std::vector<Vec3> dirs;
  for (size_t v = 0; v < t.ids.size(); ++v)
    if (static_cast<int>(v) != i) ids.push_back(t.ids[v]), dirs.push_back(t.dirs[v]);
  const Triangulation u = triangulate(ids, dirs);
  const Locator loc(u);
  const Lambda l = lambda_at(loc, t.dirs[i], scheme);
  std::map<int, double> w;
  for (int c = 0; c < 3; ++c)
    if (l.v[c] >= 0 && l.w[c] > 0) w[u.ids[l.v[c]]] += l.w[c];
  return w;
}

std::map<int, double> by_id(const Triangulation& t, const Lambda& l) {
  std::map<int, double> w;
  for (int c = 0; c < 3; ++c)
    if (l.v[c] >= 0 && l.w[c] > 0) w[t.ids[l.v[c]]] += l.w[c];
  return w;
}

void expect_same(const std::map<int, double>& a, const std::map<int, double>& b, int id) {
  ASSERT_EQ(a.size(), b.size()) << "direction id " << id;
  for (const auto& [k, w] : a) {
    ASSERT_TRUE(b.count(k)) << "direction id " << id << ": corner " << k;
    // both are the same formula on the same three directions; 1e-12 allows for the order of the corners
    EXPECT_NEAR(w, b.at(k), 1e-12) << "direction id " << id;
  }
}

std::vector<Vec3> random_cap(int n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> d;
  while (static_cast<int>(d.size()) < n) {
    const double z = u(g), phi = 2 * M_PI * u(g);
    const double s = std::sqrt(1 - z * z);
    d.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
  }
  return d;
}

// Every vertex of an even pattern, a random set and a random set with directions on the horizon: the local
// re-triangulation of the hole equals Qhull's triangulation of the set without the vertex, in both schemes, at
// interior and at boundary vertices (the arc rule).
TEST(LeaveOneOut, EqualsTheTriangulationWithoutTheDirection) {
  PatternOptions o;
  o.count = 200;
  std::vector<std::vector<Vec3>> sets{fixed_pattern(o).directions, random_cap(300, 7)};
  std::vector<Vec3> rim = random_cap(150, 11);
  for (int k = 0; k < 24; ++k) rim.push_back(dir_from_theta_phi(M_PI / 2, 2 * M_PI * (k + 0.3 * (k % 3)) / 24));
  sets.push_back(rim);
  int arcs = 0;
  for (const auto& d : sets) {
    const Triangulation t = triangulate(sequential_ids(d.size()), d);
    for (Scheme s : {Scheme::solid_angle, Scheme::planar})
      for (int i = 0; i < static_cast<int>(d.size()); ++i) {
        const Lambda l = leave_one_out_lambda(t, i, s);
        if (l.v[2] == -1) ++arcs;
        for (int c = 0; c < 3; ++c) EXPECT_NE(l.v[c], i);
        expect_same(by_id(t, l), brute_force(t, i, s), t.ids[i]);
      }
  }
  EXPECT_GT(arcs, 10);  // the arc rule was exercised
}

// A regular grid ring is co-circular: two faces hold w_i. The choice must not depend on the input order.
TEST(LeaveOneOut, CoCircularRingsChooseByIds) {
  std::vector<Vec3> d{Vec3(0, 0, 1)};
  for (int k = 0; k < 4; ++k) d.push_back(dir_from_theta_phi(0.2, k * M_PI / 2));
  for (int k = 0; k < 8; ++k) d.push_back(dir_from_theta_phi(0.6, k * M_PI / 4 + 0.1));
  std::vector<int> ids = sequential_ids(d.size());
  const Triangulation t = triangulate(ids, d);
  const Lambda a = leave_one_out_lambda(t, 0, Scheme::planar);
  // the same set given in reverse order, with the same ids
  std::vector<Vec3> rd(d.rbegin(), d.rend());
  std::vector<int> rids(ids.rbegin(), ids.rend());
  const Triangulation rt = triangulate(rids, rd);
  const Lambda b = leave_one_out_lambda(rt, static_cast<int>(d.size()) - 1, Scheme::planar);
  expect_same(by_id(t, a), by_id(rt, b), 0);
  // the zenith is on the diagonal of the square: two corners of weight 1/2, the smallest ids' face (1, 2, 3)
  const auto w = by_id(t, a);
  double sum = 0;
  for (const auto& [id, x] : w) {
    sum += x;
    EXPECT_TRUE(id >= 1 && id <= 4);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(w.at(1), 0.5, 1e-12);
  EXPECT_NEAR(w.at(3), 0.5, 1e-12);
}

// The error from inner products equals the pixel computation, also for black, duplicate, 1e6-scaled images.
TEST(LeaveOneOut, ErrorFromInnerProductsEqualsPixels) {
  const std::vector<Vec3> d = random_cap(60, 3);
  const Triangulation t = triangulate(sequential_ids(d.size()), d);
  std::mt19937_64 g(5);
  std::uniform_real_distribution<float> u(0, 1);
  const int P = 500;
  std::vector<std::vector<float>> img(d.size(), std::vector<float>(P));
  for (auto& im : img)
    for (float& x : im) x = u(g);
  const Lambda l0 = leave_one_out_lambda(t, 5, Scheme::solid_angle);
  img[7].assign(P, 0.0f);             // black
  img[8] = img[l0.v[0]];              // one that duplicates a corner of 5's prediction
  for (float& x : img[9]) x *= 1e6f;  // a million times brighter
  auto dot = [&](int a, int b) {
    double s = 0;
    for (int p = 0; p < P; ++p) s += static_cast<double>(img[a][p]) * img[b][p];
    return s;
  };
  for (int i = 0; i < static_cast<int>(d.size()); ++i) {
    const Lambda l = leave_one_out_lambda(t, i, Scheme::solid_angle);
    double direct = 0, energy = dot(i, i);
    for (int p = 0; p < P; ++p) {
      double pred = 0;
      for (int c = 0; c < 3; ++c)
        if (l.v[c] >= 0) pred += l.w[c] * img[l.v[c]][p];
      direct += (img[i][p] - pred) * (img[i][p] - pred);
    }
    for (int c = 0; c < 3; ++c)
      if (l.v[c] >= 0) energy = std::max(energy, dot(l.v[c], l.v[c]));
    // the formula cancels terms of the size of the largest image energy: 1e-14 of it
    EXPECT_NEAR(leave_one_out_error(l, i, dot), direct, 1e-14 * energy + 1e-300) << "direction " << i;
  }
  // an image predicted by its exact copy with weight 1 has no error, exactly
  Lambda one;
  one.v = {1, -1, -1}, one.w = {1, 0, 0};
  EXPECT_EQ(leave_one_out_error(one, 0, [](int, int) { return 3.25; }), 0.0);
}

}  // namespace
}  // namespace rf
