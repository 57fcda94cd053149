// Test helpers: the invariants every triangulation must satisfy, checked independently of how it was built.
#pragma once
#include <gtest/gtest.h>

#include <map>

#include "mesh/triangulation.hpp"

namespace rf {

// Ids 0 .. n-1 for a direction list.
inline std::vector<int> sequential_ids(size_t n) {
  std::vector<int> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = static_cast<int>(i);
  return ids;
}

// Solid angle of the region enclosed by the boundary edges (the edges used by one triangle only), as a fan of
// signed spherical triangles from the zenith: independent of the triangles' own areas.
inline double boundary_enclosed_solid_angle(const Triangulation& t) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& tri : t.tris)
    for (int e = 0; e < 3; ++e) directed[{tri[e], tri[(e + 1) % 3]}]++;
  double area = 0;
  const Vec3 z(0, 0, 1);
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first})) area += solid_angle(z, t.dirs[edge.first], t.dirs[edge.second]);
  return area;
}

// Edge sharing, orientation, Euler's formula, positive areas, area identity, boundary consistency.
inline void expect_valid_triangulation(const Triangulation& t, bool check_delaunay) {
  EXPECT_EQ(triangulation_problem(t), "");  // the library's own check (read_tri) agrees
  const int V = static_cast<int>(t.dirs.size());
  std::map<std::pair<int, int>, int> directed, undirected;
  for (const auto& tri : t.tris) {
    EXPECT_GT(solid_angle(t.dirs[tri[0]], t.dirs[tri[1]], t.dirs[tri[2]]), 0.0) << "triangle not counter-clockwise";
    for (int e = 0; e < 3; ++e) {
      const int a = tri[e], b = tri[(e + 1) % 3];
      directed[{a, b}]++;
      undirected[{std::min(a, b), std::max(a, b)}]++;
    }
  }
  int boundary_edges = 0;
  for (const auto& [e, n] : directed) EXPECT_EQ(n, 1) << "edge used twice in the same direction: orientation";
  for (const auto& [e, n] : undirected) {
    EXPECT_LE(n, 2) << "edge shared by more than two triangles";
    if (n == 1) ++boundary_edges;
  }
  const int E = static_cast<int>(undirected.size()), F = static_cast<int>(t.tris.size());
  EXPECT_EQ(V - E + F, 1) << "Euler's formula for a triangulated disc";
  EXPECT_EQ(boundary_edges, static_cast<int>(t.boundary.size())) << "boundary edges form one loop through the boundary";
  EXPECT_NEAR(covered_solid_angle(t), boundary_enclosed_solid_angle(t), 1e-10);
  // every vertex on a boundary edge is a boundary vertex (joined to the guardian)
  std::vector<char> on_b(V, 0);
  for (int b : t.boundary) on_b[b] = 1;
  for (const auto& [e, n] : undirected)
    if (n == 1) {
      EXPECT_TRUE(on_b[e.first] && on_b[e.second]);
    }
  for (int i = 0; i < V; ++i) EXPECT_FALSE(t.one_rings[i].empty());
  if (!check_delaunay) return;
  for (size_t i = 0; i < t.tris.size(); ++i) {
    const double c = std::cos(t.circumradius_rad[i]);
    for (int v = 0; v < V; ++v) EXPECT_LE(t.circumcentre[i].dot(t.dirs[v]), c + 1e-9) << "circumcircle not empty";
  }
}

}  // namespace rf
