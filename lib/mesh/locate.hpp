// Point location on a Triangulation: which triangle of T holds a query direction.
// A (theta, phi) bucket grid holds every triangle whose conservative (theta, phi) box meets the cell; a query tests
// the few triangles of its cell with three dot products each (the triangle's inward edge-plane normals).
#pragma once
#include <vector>

#include "mesh/triangulation.hpp"

namespace rf {

class Locator {
 public:
  explicit Locator(const Triangulation& t);
  // A triangle of T holding d (on a shared edge or vertex: the first in the cell's list), or -1 if d lies outside
  // every triangle (between the boundary and the horizon, or below the horizon).
  int find(const Vec3& d) const;
  // The same by testing every triangle; for tests.
  int find_brute_force(const Vec3& d) const;
  bool contains(int tri, const Vec3& d) const;
  const Triangulation& triangulation() const { return t_; }

 private:
  const Triangulation& t_;
  int rows_ = 1, cols_ = 1;
  std::vector<Vec3> edge_normals_;  // 3 per triangle: unit normal of the plane (origin, edge), pointing inwards
  std::vector<int> cell_start_, cell_items_;  // compressed rows: triangles of cell r*cols_+c
  int cell_of(double theta, double phi, int* row, int* col) const;
};

// Tolerance (radians) within which a direction on an edge counts as inside both triangles.
constexpr double kInsideTolRad = 1e-13;

}  // namespace rf
