#include "sim/stage.hpp"

#include <algorithm>
#include <cmath>

#include "sphere/lens.hpp"

namespace rf {

Stage hidden_stage() {
  Stage s;
  HeadPose a, b;
  a.name = "left", a.position = Vec3(-0.55, 0.35, -0.35), a.yaw_rad = 0.3;
  b.name = "right", b.position = Vec3(0.6, -0.3, -0.35), b.yaw_rad = 2.2;
  s.heads = {a, b};
  return s;
}

Vec3 beam_dir(const HeadPose& h, double pan_deg, double tilt_deg) {
  const double tau = (tilt_deg - h.tilt_range_deg / 2) * M_PI / 180;
  const double az = h.yaw_rad + pan_deg * M_PI / 180;
  return Vec3(std::sin(tau) * std::cos(az), std::sin(tau) * std::sin(az), std::cos(tau));
}

namespace {

// Where the ray from p along unit d leaves the dome (p is inside); false if it reaches the floor first.
bool hit_cloth(const Stage& s, const Vec3& p, const Vec3& d, Vec3* q) {
  const Vec3 o = p - s.dome_centre;
  const double b = o.dot(d), c = o.squaredNorm() - s.dome_radius * s.dome_radius;
  const double t = -b + std::sqrt(std::max(0.0, b * b - c));
  *q = p + t * d;
  return q->z() >= s.floor_z;
}

// Radiance of the cloth at q lit by head h (beam axis b): Lambertian, E = I cos_in / r^2, L = E / pi; the cone's
// edge is soft over its outer fifth.
double cloth_radiance(const Stage& s, const HeadPose& h, const Vec3& b, const Vec3& q) {
  const Vec3 v = q - h.position;
  const double r = v.norm();
  const double off = std::acos(std::clamp(v.dot(b) / r, -1.0, 1.0));
  const double a = h.beam_half_angle_rad;
  if (off >= a) return 0;
  const double edge = std::clamp((a - off) / (0.2 * a), 0.0, 1.0);
  const Vec3 n = (s.dome_centre - q).normalized();  // the cloth faces the inside
  const double cos_in = std::max(0.0, n.dot(-v / r));
  return h.intensity * edge * edge * (3 - 2 * edge) * cos_in / (r * r) / M_PI;
}

}  // namespace

Spot spot(const Stage& s, int head, double pan_deg, double tilt_deg) {
  const HeadPose& h = s.heads[head];
  const Vec3 b = beam_dir(h, pan_deg, tilt_deg);
  Spot out;
  out.on_cloth = hit_cloth(s, h.position, b, &out.point);
  if (!out.on_cloth) return out;
  // The cone in rings: each beam element of solid angle w lights a patch whose irradiance at the object is
  // I w cos_out / (pi |q|^2) (Lambertian cloth: the patch's size cancels); the light's direction is the
  // irradiance-weighted mean of the patches' directions, its irradiance their sum.
  const Vec3 e1 = (std::abs(b.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0)).cross(b).normalized(), e2 = b.cross(e1);
  const double a = h.beam_half_angle_rad;
  const int rings = 24, per_ring = 48;
  Vec3 sum = Vec3::Zero();
  for (int r = 0; r < rings; ++r) {
    const double x = (r + 0.5) * a / rings, e = std::clamp((a - x) / (0.2 * a), 0.0, 1.0);
    const double w_ring = 2 * M_PI * std::sin(x) * (a / rings) * e * e * (3 - 2 * e);
    for (int k = 0; k < per_ring; ++k) {
      const double az = 2 * M_PI * (k + 0.5 * (r % 2)) / per_ring;
      const Vec3 d = std::cos(x) * b + std::sin(x) * (std::cos(az) * e1 + std::sin(az) * e2);
      Vec3 q;
      if (!hit_cloth(s, h.position, d, &q)) continue;
      const Vec3 n = (s.dome_centre - q).normalized();
      const double cos_out = std::max(0.0, n.dot(-q.normalized()));
      const double E = h.intensity * (w_ring / per_ring) * cos_out / (M_PI * q.squaredNorm());
      sum += E * q.normalized();
      out.irradiance += E;
    }
  }
  out.dir = sum.normalized();
  return out;
}

Image fisheye_photo(const Stage& s, int head, double pan_deg, double tilt_deg, int size) {
  const HeadPose& h = s.heads[head];
  const Vec3 b = beam_dir(h, pan_deg, tilt_deg);
  Image img;
  img.width = img.height = size;
  img.rgb.assign(static_cast<size_t>(size) * size * 3, 0.f);
  const double C = size / 2.0, R = kFisheyeRadiusFraction * size, rho_max = 0.5 / kFisheyeRadiusFraction;
  // Only the pixels around the spot can be lit: the bounding box of the cone's rim as the lens sees it (the
  // whole image when a rim ray misses the cloth). Each pixel integrates 4 x 4 samples, as a sensor does.
  int x0 = 0, x1 = size - 1, y0 = 0, y1 = size - 1;
  {
    const Vec3 e1 = (std::abs(b.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0)).cross(b).normalized(), e2 = b.cross(e1);
    double bx0 = 1e9, bx1 = -1e9, by0 = 1e9, by1 = -1e9;
    bool all = true;
    for (int k = 0; k < 32 && all; ++k) {
      const double a = h.beam_half_angle_rad, az = 2 * M_PI * k / 32;
      const Vec3 d = std::cos(a) * b + std::sin(a) * (std::cos(az) * e1 + std::sin(az) * e2);
      Vec3 q;
      if (!hit_cloth(s, h.position, d, &q)) {
        all = false;
        break;
      }
      double u, v;
      fisheye_uv(q.normalized(), &u, &v);
      const double px = u * R + C, py = C - v * R;
      bx0 = std::min(bx0, px), bx1 = std::max(bx1, px), by0 = std::min(by0, py), by1 = std::max(by1, py);
    }
    if (all) {
      x0 = std::max(0, static_cast<int>(bx0) - 2), x1 = std::min(size - 1, static_cast<int>(bx1) + 2);
      y0 = std::max(0, static_cast<int>(by0) - 2), y1 = std::min(size - 1, static_cast<int>(by1) + 2);
    }
  }
  constexpr int kSub = 4;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      double sum = 0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const double u = (x + (sx + 0.5) / kSub - C) / R, v = (C - (y + (sy + 0.5) / kSub)) / R;
          if (std::hypot(u, v) > rho_max) continue;  // the image circle
          Vec3 q;
          if (hit_cloth(s, Vec3::Zero(), fisheye_ray(u, v).dir, &q)) sum += cloth_radiance(s, h, b, q);
        }
      float* px = img.at(x, y);
      px[0] = px[1] = px[2] = static_cast<float>(sum / (kSub * kSub));
    }
  return img;
}

}  // namespace rf
