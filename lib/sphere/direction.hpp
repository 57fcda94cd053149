// Light directions. Frame: z up, x at phi = 0, y at phi = pi/2; theta from the zenith (0 = up, pi/2 = horizon).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rf {

using Vec3 = Eigen::Vector3d;

inline Vec3 dir_from_theta_phi(double theta_rad, double phi_rad) {
  const double s = std::sin(theta_rad);
  return Vec3(s * std::cos(phi_rad), s * std::sin(phi_rad), std::cos(theta_rad));
}
inline double theta_of(const Vec3& d) { return std::atan2(std::hypot(d.x(), d.y()), d.z()); }
// phi in [0, 2 pi)
inline double phi_of(const Vec3& d) {
  double p = std::atan2(d.y(), d.x());
  if (p < 0) p += 2 * M_PI;
  return p >= 2 * M_PI ? 0.0 : p;
}
inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// d turned about the vertical axis by the angle whose cosine and sine are given (phi grows by that angle).
inline Vec3 rotate_about_z(const Vec3& d, double cos_a, double sin_a) {
  return Vec3(cos_a * d.x() - sin_a * d.y(), sin_a * d.x() + cos_a * d.y(), d.z());
}

// det(a, b, c) computed from differences, accurate for tiny triangles of unit vectors.
inline double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return a.dot((b - a).cross(c - a)); }

// Signed solid angle of the spherical triangle (a, b, c) of unit vectors, positive when counter-clockwise
// seen from outside (Van Oosterom & Strackee 1983, with atan2: stable for tiny and for large triangles).
inline double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double num = det3(a, b, c);
  const double den = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2.0 * std::atan2(num, den);
}

}  // namespace rf
