#include "light/interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rf {

Scheme parse_scheme(const std::string& name) {
  if (name == "solid-angle") return Scheme::solid_angle;
  if (name == "planar") return Scheme::planar;
  throw Error("", "scheme", "is \"" + name + "\"; expected solid-angle or planar");
}

std::string scheme_name(Scheme s) { return s == Scheme::planar ? "planar" : "solid-angle"; }

std::array<double, 3> weights_in_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Scheme scheme) {
  std::array<double, 3> w;
  if (scheme == Scheme::solid_angle) {
    w[0] = solid_angle(d, b, c), w[1] = solid_angle(a, d, c), w[2] = solid_angle(a, b, d);
  } else {
    w[0] = det3(d, b, c), w[1] = det3(a, d, c), w[2] = det3(a, b, d);
  }
  // A direction within the inside tolerance of an edge may give a tiny negative part: clamp it.
  // Normalising by the sum of the three parts (equal to the whole triangle's measure for d inside) makes the
  // partition of unity hold to rounding.
  for (double& x : w) x = std::max(0.0, x);
  const double sum = w[0] + w[1] + w[2];
  if (!(sum > 0)) {  // degenerate triangle: fall back to the nearest corner
    const Vec3* p[3] = {&a, &b, &c};
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if (d.dot(*p[k]) > d.dot(*p[best])) best = k;
    w = {0, 0, 0};
    w[best] = 1;
    return w;
  }
  for (double& x : w) x /= sum;
  return w;
}

Lambda lambda_in_triangle(const Triangulation& t, int tri, const Vec3& d, Scheme scheme) {
  const auto& v = t.tris[tri];
  Lambda l;
  l.v = v;
  l.triangle = tri;
  l.w = weights_in_triangle(t.dirs[v[0]], t.dirs[v[1]], t.dirs[v[2]], d, scheme);
  return l;
}

Lambda lambda_on_arc(const Triangulation& t, const Vec3& d) { return lambda_on_arc(t.dirs, t.boundary, d); }

Lambda lambda_on_arc(const std::vector<Vec3>& dirs, const std::vector<int>& b, const Vec3& d) {
  const int m = static_cast<int>(b.size());
  Lambda l;
  if (m == 1) {
    l.v = {b[0], -1, -1}, l.w = {1, 0, 0};
    return l;
  }
  const double phi = phi_of(d);
  // first boundary vertex with phi_k > phi; j is the one before it (wrapping around 2 pi)
  auto it = std::upper_bound(b.begin(), b.end(), phi, [&](double p, int vtx) { return p < phi_of(dirs[vtx]); });
  const int k = static_cast<int>(it - b.begin()) % m;
  const int j = (k + m - 1) % m;
  double pj = phi_of(dirs[b[j]]), pk = phi_of(dirs[b[k]]), p = phi;
  if (pk <= pj) {  // wrap-around: duplicate the lowest-phi vertex at phi + 2 pi
    pk += 2 * M_PI;
    if (p < pj) p += 2 * M_PI;
  }
  const double span = pk - pj;
  l.v = {b[j], b[k], -1};
  if (!(span > 0)) {
    l.w = {1, 0, 0};
    return l;
  }
  const double wk = std::clamp((p - pj) / span, 0.0, 1.0);
  l.w = {1 - wk, wk, 0};
  return l;
}

Lambda lambda_at(const Locator& loc, const Vec3& d, Scheme scheme) {
  const int tri = loc.find(d);
  if (tri >= 0) return lambda_in_triangle(loc.triangulation(), tri, d, scheme);
  return lambda_on_arc(loc.triangulation(), d);
}

}  // namespace rf
