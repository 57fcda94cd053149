#include "mesh/triangulation.hpp"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertexSet.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"

namespace rf {
namespace {

std::string deg(double rad) {
  std::ostringstream s;
  s.precision(6);
  s << rad * 180 / M_PI << "°";
  return s.str();
}

std::string dir_field(const std::vector<int>& ids, int v) { return "direction id " + std::to_string(ids[v]); }

// The closest other direction to v (brute force: used only to explain an error).
int closest_to(const std::vector<Vec3>& dirs, int v) {
  int best = -1;
  double best_angle = 10;
  for (int j = 0; j < static_cast<int>(dirs.size()); ++j) {
    if (j == v) continue;
    const double a = angle_between(dirs[v], dirs[j]);
    if (a < best_angle) best_angle = a, best = j;
  }
  return best;
}

[[noreturn]] void near_duplicate(const std::vector<int>& ids, const std::vector<Vec3>& dirs, int a, int b,
                                 double min_sep) {
  throw Error("", "directions",
              "ids " + std::to_string(ids[a]) + " and " + std::to_string(ids[b]) + " are " +
                  deg(angle_between(dirs[a], dirs[b])) + " apart, closer than the minimum separation " + deg(min_sep) +
                  "; remove one of them");
}

}  // namespace

Triangulation triangulate(const std::vector<int>& ids, const std::vector<Vec3>& in_dirs,
                          const TriangulateOptions& opt) {
  const int n = static_cast<int>(in_dirs.size());
  if (n < 3) throw Error("", "directions", "needs at least 3 directions, got " + std::to_string(n));
  Triangulation t;
  t.ids = ids;
  t.dirs.reserve(n);
  for (int i = 0; i < n; ++i) {
    Vec3 d = in_dirs[i];
    if (!d.allFinite() || std::abs(d.norm() - 1) > 1e-9)
      throw Error("", dir_field(ids, i), "is not a finite unit vector");
    if (d.z() < -opt.horizon_tol)
      throw Error("", dir_field(ids, i),
                  "is below the horizon (theta " + deg(theta_of(d)) + "); only the upper hemisphere is sampled");
    if (d.z() < 0) d.z() = 0, d.normalize();
    t.dirs.push_back(d);
  }

  // Qhull input: the directions, then the guardian.
  std::vector<double> coords(3 * (n + 1));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) coords[3 * i + c] = t.dirs[i][c];
  coords[3 * n + 2] = -1.0;
  const int guardian = n;

  orgQhull::Qhull qh;
  std::ostringstream qh_err;
  qh.setErrorStream(&qh_err);
  qh.setOutputStream(&qh_err);
  try {
    qh.runQhull("", 3, n + 1, coords.data(), "Qt");
  } catch (const std::exception& e) {
    const std::string msg = std::string(e.what()) + " " + qh_err.str();
    if (msg.find("flat") != std::string::npos || msg.find("coplanar") != std::string::npos ||
        msg.find("dimension") != std::string::npos)
      throw Error("", "directions",
                  "the directions and the guardian below the horizon lie in one plane (e.g. all on one great "
                  "circle through the zenith): they span no cap of the hemisphere");
    throw Error("", "directions", "Qhull failed: " + std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
  }

  // Qhull does not keep points it cannot separate from a facet: each must be a vertex.
  std::vector<char> is_vertex(n + 1, 0);
  for (const orgQhull::QhullVertex& v : qh.vertexList()) is_vertex[v.point().id()] = 1;
  for (int i = 0; i < n; ++i)
    if (!is_vertex[i]) near_duplicate(ids, t.dirs, i, closest_to(t.dirs, i), opt.min_separation_rad);
  if (!is_vertex[guardian]) throw Error("", "directions", "the guardian below the horizon is not on the hull");

  std::set<int> boundary;
  std::vector<std::array<int, 3>> skirt;
  for (const orgQhull::QhullFacet& f : qh.facetList()) {
    std::array<int, 3> v{};
    int k = 0;
    for (const orgQhull::QhullVertex& qv : f.vertices()) {
      if (k == 3) throw Error("", "directions", "Qhull returned a facet that is not a triangle");
      v[k++] = qv.point().id();
    }
    if (k != 3) throw Error("", "directions", "Qhull returned a degenerate facet");
    // Orient counter-clockwise seen from outside the hull: the facet's outward normal (Qhull's hyperplane).
    const Vec3 normal(f.hyperplane().coordinates()[0], f.hyperplane().coordinates()[1],
                      f.hyperplane().coordinates()[2]);
    const Vec3 p0(coords.data() + 3 * v[0]), p1(coords.data() + 3 * v[1]), p2(coords.data() + 3 * v[2]);
    if ((p1 - p0).cross(p2 - p0).dot(normal) < 0) std::swap(v[1], v[2]);
    if (v[0] == guardian || v[1] == guardian || v[2] == guardian) {
      for (int c : v)
        if (c != guardian) boundary.insert(c);
      skirt.push_back(v);
      continue;
    }
    t.tris.push_back(v);
  }
  if (t.tris.empty()) throw Error("", "directions", "no triangle lies on the upper hemisphere");

  // Every triangle of T must face away from the centre (else the directions do not form a convex cap).
  for (const auto& tri : t.tris) {
    const Vec3 &a = t.dirs[tri[0]], &b = t.dirs[tri[1]], &c = t.dirs[tri[2]];
    const Vec3 nrm = (b - a).cross(c - a);
    if (!(a.dot(nrm) > 0))
      throw Error("", "directions",
                  "triangle of ids " + std::to_string(ids[tri[0]]) + ", " + std::to_string(ids[tri[1]]) + ", " +
                      std::to_string(ids[tri[2]]) +
                      " passes through the centre of the sphere: the directions lie on one great circle");
    const Vec3 cc = nrm.normalized();
    t.circumcentre.push_back(cc);
    t.circumradius_rad.push_back(angle_between(cc, a));
  }
  // Deterministic order, independent of Qhull's facet order: by smallest vertex, rotated to start there.
  {
    std::vector<size_t> order(t.tris.size());
    for (size_t i = 0; i < order.size(); ++i) {
      auto& tri = t.tris[i];
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
      order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return t.tris[x] < t.tris[y]; });
    std::vector<std::array<int, 3>> tris;
    std::vector<Vec3> cc;
    std::vector<double> cr;
    for (size_t i : order)
      tris.push_back(t.tris[i]), cc.push_back(t.circumcentre[i]), cr.push_back(t.circumradius_rad[i]);
    t.tris.swap(tris), t.circumcentre.swap(cc), t.circumradius_rad.swap(cr);
  }

  // One-rings from the edges of T; near-duplicates show as short edges (a nearest neighbour on the sphere is
  // always a Delaunay neighbour).
  std::vector<std::set<int>> rings(n);
  for (const auto& tri : t.tris)
    for (int e = 0; e < 3; ++e) {
      const int a = tri[e], b = tri[(e + 1) % 3];
      rings[a].insert(b), rings[b].insert(a);
    }
  auto check_edge = [&](int a, int b) {
    if (angle_between(t.dirs[a], t.dirs[b]) < opt.min_separation_rad)
      near_duplicate(ids, t.dirs, a, b, opt.min_separation_rad);
  };
  for (int a = 0; a < n; ++a)
    for (int b : rings[a])
      if (a < b) check_edge(a, b);
  for (const auto& s : skirt)
    for (int e = 0; e < 3; ++e)
      if (s[e] != guardian && s[(e + 1) % 3] != guardian) check_edge(s[e], s[(e + 1) % 3]);
  t.one_rings.resize(n);
  for (int i = 0; i < n; ++i) {
    if (rings[i].empty()) throw Error("", dir_field(ids, i), "belongs to no triangle of the upper hemisphere");
    t.one_rings[i].assign(rings[i].begin(), rings[i].end());
  }

  t.boundary.assign(boundary.begin(), boundary.end());
  std::sort(t.boundary.begin(), t.boundary.end(), [&](int a, int b) {
    const double pa = phi_of(t.dirs[a]), pb = phi_of(t.dirs[b]);
    return pa != pb ? pa < pb : ids[a] < ids[b];
  });
  return t;
}

double covered_solid_angle(const Triangulation& t) {
  double s = 0;
  for (const auto& tri : t.tris) s += solid_angle(t.dirs[tri[0]], t.dirs[tri[1]], t.dirs[tri[2]]);
  return s;
}

std::string triangulation_problem(const Triangulation& t) {
  const long V = static_cast<long>(t.dirs.size());
  std::unordered_map<long, int> directed;  // key a * V + b
  std::vector<char> used(V, 0), on_boundary(V, 0);
  for (size_t i = 0; i < t.tris.size(); ++i) {
    const auto& tri = t.tris[i];
    if (!(t.dirs[tri[0]].cross(t.dirs[tri[1]]).dot(t.dirs[tri[2]]) > 0))
      return "triangle " + std::to_string(i) + " is not counter-clockwise seen from outside";
    for (int e = 0; e < 3; ++e) {
      used[tri[e]] = 1;
      if (++directed[tri[e] * V + tri[(e + 1) % 3]] > 1)
        return "the edge " + std::to_string(t.ids[tri[e]]) + "-" + std::to_string(t.ids[tri[(e + 1) % 3]]) +
               " is in two triangles of the same orientation";
    }
  }
  long edges = 0, boundary_edges = 0;
  for (int b : t.boundary) on_boundary[b] = 1;
  for (const auto& [key, n] : directed) {
    const long a = key / V, b = key % V;
    const bool twin = directed.count(b * V + a) > 0;
    if (!twin) {
      ++boundary_edges, ++edges;
      if (!on_boundary[a] || !on_boundary[b])
        return "the edge " + std::to_string(t.ids[a]) + "-" + std::to_string(t.ids[b]) +
               " has a triangle on one side only but is not on the boundary (a triangle is missing)";
    } else if (a < b) {
      ++edges;
    }
  }
  for (long v = 0; v < V; ++v)
    if (!used[v]) return "direction " + std::to_string(t.ids[v]) + " is in no triangle";
  if (V - edges + static_cast<long>(t.tris.size()) != 1)
    return "its triangles do not form one disc (V - E + F is not 1)";
  if (boundary_edges != static_cast<long>(t.boundary.size()))
    return "its boundary edges do not form one loop through the " + std::to_string(t.boundary.size()) +
           " boundary directions";
  return "";
}

}  // namespace rf
