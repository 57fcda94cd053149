// Every image <-> direction mapping of the toolkit in one place (as COLMAP's sensor/models.h keeps its cameras):
// what a pixel of an environment map or of the calibration camera looks at, and back. Directions in the frame of
// sphere/direction.hpp (z up, x at phi = 0).
#pragma once
#include "sphere/direction.hpp"

namespace rf {

// Equidistant fish-eye, the calibration camera of section 5.2 at the centre of the tent looking up, the image's top
// edge toward +y (so image right is -x); theta = (pi / 2) rho, the first term of Kannala and Brandt's model.
// (u, v): the image position from the centre in units of the radius at theta = 90 degrees, u right, v up.
struct FisheyeRay {
  Vec3 dir;
  double sin_ratio;  // sin(theta) / rho (pi / 2 at the centre): the solid angle of a pixel is sin_ratio (pi / 2) / R^2
};
inline FisheyeRay fisheye_ray(double u, double v) {
  const double rho = std::hypot(u, v);
  const double theta = M_PI / 2 * rho;
  const double s = rho > 0 ? std::sin(theta) / rho : M_PI / 2;
  return {Vec3(-u * s, v * s, std::cos(theta)), s};
}
// The image position (u, v) of a unit direction w.
inline void fisheye_uv(const Vec3& w, double* u, double* v) {
  const double theta = std::acos(std::clamp(w.z(), -1.0, 1.0)), rho = theta / (M_PI / 2);
  const double s = rho > 0 ? std::sin(theta) / rho : M_PI / 2;
  *u = -w.x() / s, *v = w.y() / s;
}

// Latitude-longitude (equirectangular), Blender's convention: the top row is the zenith, the bottom row the nadir;
// the centre column looks along +x (phi = 0) and phi grows to the left.
inline double latlong_phi(double x_px, double width) { return M_PI - 2 * M_PI * x_px / width; }

// Debevec's angular map (light probe): (u, v) in the unit disc, u right, v up; the angle from the centre, which
// looks along +x, is pi r; image up is +z, image right is -y. Returns sin(pi r) / r (pi at the centre) in *scale,
// for the texel's solid angle.
inline Vec3 angular_dir(double u, double v, double* scale) {
  const double r = std::hypot(u, v);
  const double a = M_PI * r;
  const double s = r > 0 ? std::sin(a) / r : M_PI;
  *scale = s;
  return Vec3(std::cos(a), -u * s, v * s);
}

}  // namespace rf
