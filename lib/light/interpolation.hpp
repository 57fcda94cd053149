// Interpolation weights lambda_i(d) of paper section 6 and Appendix A (Eq. 9-13).
#pragma once
#include <array>
#include <string>

#include "mesh/locate.hpp"

namespace rf {

enum class Scheme {
  // The paper's: ratios of spherical solid angles (Eq. 11). Not exactly continuous across a shared edge: on the
  // edge the weights depend on each triangle's third vertex (jumps of ~1e-4 on 5 degree edges).
  solid_angle,
  // Planar barycentric coordinates of the ray's hit on the flat triangle (the hit Appendix A computes):
  // lambda_a = det(d, b, c) / (det(d, b, c) + det(a, d, c) + det(a, b, d)). Exactly continuous.
  planar,
};
Scheme parse_scheme(const std::string& name);  // "solid-angle" or "planar"
std::string scheme_name(Scheme s);

struct Lambda {
  std::array<int, 3> v{{-1, -1, -1}};  // vertex indices; v[2] = -1 for the boundary arc case
  std::array<double, 3> w{{0, 0, 0}};  // non-negative, sum to 1
  int triangle = -1;                   // triangle of T, or -1 for the arc between boundary vertices (Eq. 12-13)
};

// Weights at a unit direction d. Inside T: the three corners of the triangle holding d (Eq. 11, or planar);
// outside: the two boundary vertices around d's azimuth, linear in phi with the wrap-around (Eq. 12-13).
Lambda lambda_at(const Locator& loc, const Vec3& d, Scheme scheme);
// The same weights for a known triangle (for tests of the continuity across edges).
Lambda lambda_in_triangle(const Triangulation& t, int tri, const Vec3& d, Scheme scheme);
Lambda lambda_on_arc(const Triangulation& t, const Vec3& d);
// The weights of d in the triangle (a, b, c) (counter-clockwise seen from outside), clamped and summing to 1.
std::array<double, 3> weights_in_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Scheme scheme);
// The arc rule for a boundary given as vertex indices into dirs, sorted by ascending phi (ties by id).
Lambda lambda_on_arc(const std::vector<Vec3>& dirs, const std::vector<int>& boundary, const Vec3& d);

}  // namespace rf
