// Triangulation of the hemispherical hull of a direction set (paper Appendix A, Eq. 6).
// The convex hull (Qhull, triangulated output) of D and a guardian g at theta = pi; the triangles that do not touch
// g form T, the vertices joined to g are the boundary. On the sphere this hull is the spherical Delaunay
// triangulation, so every triangle's circumcircle holds no other direction.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sphere/direction.hpp"

namespace rf {

struct Triangulation {
  std::vector<int> ids;                     // set id of each vertex (vertex index = position in the set)
  std::vector<Vec3> dirs;                   // unit directions, z >= 0
  std::vector<std::array<int, 3>> tris;     // vertex indices, counter-clockwise seen from outside the sphere
  std::vector<Vec3> circumcentre;           // per triangle: the spherical circumcentre (unit, on the triangle's side)
  std::vector<double> circumradius_rad;     // per triangle: angle from the circumcentre to each corner
  std::vector<int> boundary;                // vertices joined to the guardian, by ascending phi (ties by id)
  std::vector<std::vector<int>> one_rings;  // per vertex: neighbours sharing an edge of T (Eq. 6), ascending
};

// What is wrong with a triangulation read from a file (hand-edited, or of another set), or "" if nothing: the cheap
// invariants of triangulate's output, each triangle counter-clockwise from outside, every edge in at most two
// triangles and once in each direction, Euler's V - E + F = 1 of a disc, the boundary edges one loop through the
// boundary vertices, every vertex in a triangle.
std::string triangulation_problem(const Triangulation& t);

struct TriangulateOptions {
  // Directions closer than this are rejected as near-duplicates (Qhull cannot keep both apart reliably, and the
  // images of two such directions carry the same information). Default 0.001 degrees.
  double min_separation_rad = 0.001 * M_PI / 180;
  // Directions with z in [-horizon_tol, 0) count as on the horizon; below that they are rejected.
  double horizon_tol = 1e-12;
};

// Throws rf::Error (field "directions[i]" or "directions") for fewer than 3 directions, directions below the
// horizon, near-duplicates, and sets that do not span a cap (all on one great circle through the zenith, ...).
Triangulation triangulate(const std::vector<int>& ids, const std::vector<Vec3>& dirs,
                          const TriangulateOptions& opt = {});

// Sum of the solid angles of T (steradians).
double covered_solid_angle(const Triangulation& t);

}  // namespace rf
