#include "refine/leave_one_out.hpp"

#include <algorithm>
#include <climits>

namespace rf {

namespace {
constexpr int kGuardian = -2;
// Relative tolerance of the plane tests: a point within this fraction of the face's size of its plane counts as on
// it (co-circular on the sphere), so that either face of a co-circular quad qualifies and the tie rule decides.
constexpr double kPlaneTol = 1e-12;
}  // namespace

Lambda leave_one_out_lambda(const Triangulation& t, int i, Scheme scheme) {
  const Vec3& p = t.dirs[i];
  std::vector<int> pts = t.one_rings[i];
  const bool on_boundary = std::find(t.boundary.begin(), t.boundary.end(), i) != t.boundary.end();
  if (on_boundary) pts.push_back(kGuardian);
  const Vec3 guardian(0, 0, -1);
  auto pos = [&](int v) -> const Vec3& { return v == kGuardian ? guardian : t.dirs[v]; };
  auto key = [&](int v) { return v == kGuardian ? INT_MAX : t.ids[v]; };

  const int k = static_cast<int>(pts.size());
  std::array<int, 3> best{{-1, -1, -1}};
  std::array<int, 3> best_key{{INT_MAX, INT_MAX, INT_MAX}};
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      for (int c = b + 1; c < k; ++c) {
        const Vec3 &A = pos(pts[a]), &B = pos(pts[b]), &C = pos(pts[c]);
        Vec3 n = (B - A).cross(C - A);
        const double scale = n.norm();
        const double front = n.dot(p - A);
        if (!(std::abs(front) > kPlaneTol * scale)) continue;  // i on the face's plane: no face of the hole
        if (front < 0) n = -n;
        bool face = true;  // every other ring point behind the plane (or on it): a face of the ring's hull i sees
        for (int q = 0; q < k && face; ++q)
          if (q != a && q != b && q != c) face = n.dot(pos(pts[q]) - A) <= kPlaneTol * scale;
        if (!face) continue;
        // the ray from the centre through w_i crosses the face: w_i = alpha A + beta B + gamma C, all >= 0
        const double D = A.dot(B.cross(C));
        if (D == 0) continue;
        const double al = p.dot(B.cross(C)) / D, be = A.dot(p.cross(C)) / D, ga = A.dot(B.cross(p)) / D;
        const double tol = -1e-13;
        if (al < tol || be < tol || ga < tol) continue;
        std::array<int, 3> kk{{key(pts[a]), key(pts[b]), key(pts[c])}};
        std::sort(kk.begin(), kk.end());
        if (kk < best_key) best_key = kk, best = {pts[a], pts[b], pts[c]};
      }

  Lambda l;
  if (best[0] == -1) {  // no face found (a ring that is not a proper hole): the nearest neighbour predicts
    int nearest = t.one_rings[i][0];
    for (int v : t.one_rings[i])
      if (p.dot(t.dirs[v]) > p.dot(t.dirs[nearest])) nearest = v;
    l.v = {nearest, -1, -1}, l.w = {1, 0, 0};
    return l;
  }
  if (std::find(best.begin(), best.end(), kGuardian) != best.end()) {
    // w_i lies outside the triangulation without i: the arc rule over its new boundary (i gone, the face's two
    // ring vertices on it)
    std::vector<int> boundary;
    for (int v : t.boundary)
      if (v != i) boundary.push_back(v);
    for (int v : best)
      if (v != kGuardian && std::find(boundary.begin(), boundary.end(), v) == boundary.end()) boundary.push_back(v);
    std::sort(boundary.begin(), boundary.end(), [&](int x, int y) {
      const double px = phi_of(t.dirs[x]), py = phi_of(t.dirs[y]);
      return px != py ? px < py : t.ids[x] < t.ids[y];
    });
    return lambda_on_arc(t.dirs, boundary, p);
  }
  // counter-clockwise seen from outside, as the triangles of T
  if (det3(t.dirs[best[0]], t.dirs[best[1]], t.dirs[best[2]]) < 0) std::swap(best[1], best[2]);
  l.v = best;
  l.w = weights_in_triangle(t.dirs[best[0]], t.dirs[best[1]], t.dirs[best[2]], p, scheme);
  return l;
}

double leave_one_out_error(const Lambda& l, int i, const std::function<double(int, int)>& ip) {
  double e = ip(i, i);
  for (int a = 0; a < 3; ++a) {
    if (l.v[a] < 0 || l.w[a] == 0) continue;
    e -= 2 * l.w[a] * ip(l.v[a], i);
    for (int b = 0; b < 3; ++b)
      if (l.v[b] >= 0 && l.w[b] != 0) e += l.w[a] * l.w[b] * ip(l.v[a], l.v[b]);
  }
  return std::max(0.0, e);
}

}  // namespace rf
