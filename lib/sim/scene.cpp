#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace rf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Hit {
  double t = kInf;
  Vec3 n;
  int material = -1;
};

void hit_sphere(const Primitive& p, const Vec3& o, const Vec3& d, Hit& h) {
  const Vec3 oc = o - p.centre;
  const double b = oc.dot(d), c = oc.squaredNorm() - p.radius * p.radius;
  const double disc = b * b - c;
  if (disc < 0) return;
  const double s = std::sqrt(disc);
  for (double t : {-b - s, -b + s})
    if (t > 1e-9 && t < h.t) {
      h.t = t, h.n = (o + t * d - p.centre) / p.radius, h.material = p.material;
      return;
    }
}

void hit_cylinder(const Primitive& p, const Vec3& o, const Vec3& d, Hit& h) {
  const Vec3 oc = o - p.centre;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = oc.x() * d.x() + oc.y() * d.y(), c = oc.x() * oc.x() + oc.y() * oc.y() - p.radius * p.radius;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      for (double t : {(-b - s) / a, (-b + s) / a}) {
        const double z = oc.z() + t * d.z();
        if (t > 1e-9 && t < h.t && z >= 0 && z <= p.height) {
          const Vec3 q = oc + t * d;
          h.t = t, h.n = Vec3(q.x(), q.y(), 0) / p.radius, h.material = p.material;
          break;
        }
      }
    }
  }
  if (std::abs(d.z()) > 1e-15)
    for (double zc : {0.0, p.height}) {
      const double t = (zc - oc.z()) / d.z();
      const Vec3 q = oc + t * d;
      if (t > 1e-9 && t < h.t && q.x() * q.x() + q.y() * q.y() <= p.radius * p.radius)
        h.t = t, h.n = Vec3(0, 0, zc == 0 ? -1 : 1), h.material = p.material;
    }
}

void hit_box(const Primitive& p, const Vec3& o, const Vec3& d, Hit& h) {
  double t0 = -kInf, t1 = kInf;
  int axis0 = -1, axis1 = -1;
  for (int a = 0; a < 3; ++a) {
    const double lo = p.centre[a] - p.half[a], hi = p.centre[a] + p.half[a];
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < lo || o[a] > hi) return;
      continue;
    }
    double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta, axis0 = a;
    if (tb < t1) t1 = tb, axis1 = a;
  }
  if (t0 > t1) return;
  double t = t0;
  int axis = axis0;
  if (t <= 1e-9) t = t1, axis = axis1;
  if (t <= 1e-9 || t >= h.t || axis < 0) return;
  Vec3 n(0, 0, 0);
  n[axis] = (o[axis] + t * d[axis] > p.centre[axis]) ? 1 : -1;
  h.t = t, h.n = n, h.material = p.material;
}

Hit trace(const Scene& s, const Vec3& o, const Vec3& d) {
  Hit h;
  for (const auto& p : s.prims) {
    switch (p.kind) {
      case Primitive::sphere: hit_sphere(p, o, d, h); break;
      case Primitive::cylinder: hit_cylinder(p, o, d, h); break;
      case Primitive::box: hit_box(p, o, d, h); break;
    }
  }
  return h;
}

bool occluded(const Scene& s, const Vec3& o, const Vec3& d) { return trace(s, o, d).material >= 0; }

Vec3 schlick(const Vec3& f0, double cos_t) {
  const double m = std::pow(1 - std::clamp(cos_t, 0.0, 1.0), 5);
  return f0 + (Vec3(1, 1, 1) - f0) * m;
}

// Diffuse + GGX specular BRDF times cos(n, l).
Vec3 brdf_cos(const Material& m, const Vec3& n, const Vec3& v, const Vec3& l) {
  const double nl = n.dot(l), nv = n.dot(v);
  if (nl <= 0 || nv <= 0) return Vec3(0, 0, 0);
  Vec3 f = m.diffuse / M_PI;
  if (m.f0.maxCoeff() > 0) {
    const Vec3 hv = (v + l).normalized();
    const double nh = n.dot(hv), a2 = m.roughness * m.roughness;
    const double den = nh * nh * (a2 - 1) + 1;
    const double D = a2 / (M_PI * den * den);
    const double k = m.roughness / 2;  // Smith-Schlick visibility
    const double G = (nl / (nl * (1 - k) + k)) * (nv / (nv * (1 - k) + k));
    f += schlick(m.f0, v.dot(hv)) * (D * G / (4 * nl * nv));
  }
  return f * nl;
}

Primitive sphere(Vec3 c, double r, int mat) { return {Primitive::sphere, c, r, 0, Vec3(0, 0, 0), mat}; }
Primitive cylinder(Vec3 base, double r, double h, int mat) {
  return {Primitive::cylinder, base, r, h, Vec3(0, 0, 0), mat};
}
Primitive box(Vec3 c, Vec3 half, int mat) { return {Primitive::box, c, 0, 0, half, mat}; }

}  // namespace

const std::vector<std::string>& scene_names() {
  static const std::vector<std::string> names{"bottle", "board", "figure", "mirror-sphere", "diffuse-sphere", "empty"};
  return names;
}

Scene make_scene(const std::string& name) {
  Scene s;
  s.name = name;
  const Material floor{Vec3(0.05, 0.05, 0.05), Vec3(0, 0, 0), 1, false};  // dark cloth on the box
  if (name == "bottle") {
    // Green glass with red liquid: glossy coat (F0 0.04, alpha 0.03) over a coloured body; a cylinder, so the
    // reflectance field is anisotropic (highlights move along the axis slowly, around it quickly).
    s.materials = {floor,
                   {Vec3(0.55, 0.06, 0.05), Vec3(0.05, 0.05, 0.05), 0.03, false},
                   {Vec3(0.05, 0.30, 0.08), Vec3(0.05, 0.05, 0.05), 0.03, false}};
    // Body, a domed shoulder (a sphere whose lower half hides in the body: its normals cover the upper
    // hemisphere, so every light direction puts a highlight on it), and the neck.
    s.prims = {box(Vec3(0, 0, -0.95), Vec3(1.2, 1.2, 0.15), 0), cylinder(Vec3(0, 0, -0.8), 0.38, 0.95, 1),
               cylinder(Vec3(0, 0, 0.15), 0.38, 0.1, 2), sphere(Vec3(0, 0, 0.25), 0.38, 2),
               cylinder(Vec3(0, 0, 0.5), 0.12, 0.4, 2)};
  } else if (name == "board") {
    // A circuit board: diffuse green, metal strips and plastic parts, pins and fins that cast shadows.
    s.materials = {{Vec3(0.06, 0.25, 0.08), Vec3(0.02, 0.02, 0.02), 0.3, false},   // board
                   {Vec3(0.02, 0.02, 0.02), Vec3(0.9, 0.85, 0.7), 0.12, false},    // metal
                   {Vec3(0.15, 0.15, 0.18), Vec3(0.04, 0.04, 0.04), 0.08, false},  // black plastic
                   {Vec3(0.6, 0.55, 0.4), Vec3(0.04, 0.04, 0.04), 0.2, false}};    // beige plastic
    s.prims = {box(Vec3(0, 0, -0.6), Vec3(1.1, 1.1, 0.05), 0), box(Vec3(0.3, -0.4, -0.5), Vec3(0.25, 0.3, 0.05), 1),
               box(Vec3(-0.3, 0.35, -0.4), Vec3(0.3, 0.25, 0.15), 2),
               box(Vec3(0.4, 0.5, -0.45), Vec3(0.15, 0.2, 0.1), 3)};
    for (int k = 0; k < 7; ++k)  // fins of a heat sink
      s.prims.push_back(box(Vec3(-0.1 + 0.09 * k, -0.3, -0.3), Vec3(0.012, 0.28, 0.25), 1));
    for (int k = 0; k < 6; ++k)  // pins
      s.prims.push_back(cylinder(Vec3(-0.7, -0.6 + 0.2 * k, -0.55), 0.025, 0.35, 1));
  } else if (name == "figure") {
    // A shiny ceramic teddy: spheres of every orientation, so every normal appears (the hard isotropic case).
    const Material ceramic{Vec3(0.7, 0.68, 0.62), Vec3(0.05, 0.05, 0.05), 0.05, false};
    s.materials = {floor, ceramic};
    s.prims = {box(Vec3(0, 0, -0.95), Vec3(1.2, 1.2, 0.15), 0),
               sphere(Vec3(0, 0, -0.35), 0.45, 1),
               sphere(Vec3(0, 0, 0.35), 0.32, 1),
               sphere(Vec3(0.05, 0.24, 0.62), 0.11, 1),
               sphere(Vec3(0.05, -0.24, 0.62), 0.11, 1),
               sphere(Vec3(0.22, 0.38, -0.2), 0.15, 1),
               sphere(Vec3(0.22, -0.38, -0.2), 0.15, 1),
               sphere(Vec3(0.3, 0, 0.28), 0.1, 1)};
  } else if (name == "mirror-sphere") {
    s.materials = {{Vec3(0, 0, 0), Vec3(0.9, 0.9, 0.9), 0, true}};
    s.prims = {sphere(Vec3(0, 0, 0), 0.9, 0)};
  } else if (name == "diffuse-sphere") {
    s.materials = {{Vec3(0.7, 0.7, 0.7), Vec3(0, 0, 0), 1, false}};
    s.prims = {sphere(Vec3(0, 0, 0), 0.9, 0)};
  } else if (name != "empty") {
    throw Error("", "scene",
                "is \"" + name + "\"; expected bottle, board, figure, mirror-sphere, diffuse-sphere or empty");
  }
  return s;
}

Image render(const Scene& scene, const Camera& cam, const Kernel& kernel, const Vec3& light_dir,
             const RenderOptions& opt) {
  Image img;
  img.width = opt.width, img.height = opt.height;
  img.rgb.assign(static_cast<size_t>(opt.width) * opt.height * 3, 0.f);
  const Vec3 V = cam.to_camera.normalized();
  const Vec3 R = Vec3(0, 0, 1).cross(V).normalized();  // image right
  const Vec3 U = V.cross(R);                           // image up
  const std::vector<KernelSample> samples = sample_kernel(kernel, light_dir, opt.kernel_rings);
  const double power = kernel.power();
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < opt.height; ++y)
    for (int x = 0; x < opt.width; ++x) {
      const double px = (2 * (x + 0.5) / opt.width - 1) * cam.half_extent;
      const double py = (1 - 2 * (y + 0.5) / opt.height) * cam.half_extent * opt.height / opt.width;
      const Vec3 o = px * R + py * U + 4 * V;
      const Hit h = trace(scene, o, -V);
      if (h.material < 0) continue;
      const Material& m = scene.materials[h.material];
      const Vec3 p = o - h.t * V + 1e-7 * h.n;
      Vec3 L(0, 0, 0);
      if (m.mirror) {
        const Vec3 r = 2 * h.n.dot(V) * h.n - V;
        const double k = kernel.eval(angle_between(r, light_dir)) / power;  // radiance of a unit-power source
        if (k > 0 && !occluded(scene, p, r)) L = schlick(m.f0, h.n.dot(V)) * k;
      } else {
        for (const auto& s : samples) {
          if (h.n.dot(s.dir) <= 0) continue;
          if (occluded(scene, p, s.dir)) continue;
          L += s.weight * brdf_cos(m, h.n, V, s.dir);
        }
      }
      float* out = img.at(x, y);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(L[c]);
    }
  return img;
}

}  // namespace rf
