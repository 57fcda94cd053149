#include "mesh/locate.hpp"

#include <algorithm>
#include <cmath>

namespace rf {
namespace {

// Largest z on the great-circle arc from a to b (both with z >= 0): an endpoint, or the arc's highest point.
double arc_max_z(const Vec3& a, const Vec3& b) {
  Vec3 n = a.cross(b);
  const double len = n.norm();
  double zmax = std::max(a.z(), b.z());
  if (len < 1e-300) return zmax;
  n /= len;
  Vec3 q = Vec3(0, 0, 1) - n.z() * n;  // projection of the zenith onto the circle's plane
  if (q.norm() < 1e-300) return zmax;
  q.normalize();
  if (a.cross(q).dot(n) >= 0 && q.cross(b).dot(n) >= 0) zmax = std::max(zmax, q.z());
  return zmax;
}

}  // namespace

Locator::Locator(const Triangulation& t) : t_(t) {
  const int nt = static_cast<int>(t.tris.size());
  rows_ = std::max(1, static_cast<int>(std::lround(std::sqrt(nt / 2.0))));
  cols_ = 4 * rows_;
  edge_normals_.resize(3 * static_cast<size_t>(nt));
  std::vector<std::vector<int>> cells(static_cast<size_t>(rows_) * cols_);
  const Vec3 zenith(0, 0, 1);
  for (int i = 0; i < nt; ++i) {
    const auto& tri = t.tris[i];
    for (int e = 0; e < 3; ++e) {
      const Vec3& a = t.dirs[tri[e]];
      const Vec3& b = t.dirs[tri[(e + 1) % 3]];
      edge_normals_[3 * i + e] = a.cross(b - a).normalized();  // = a x b, accurate for short edges
    }
    double zmax = 0, zmin = 1;
    for (int e = 0; e < 3; ++e) {
      zmin = std::min(zmin, t.dirs[tri[e]].z());
      zmax = std::max(zmax, arc_max_z(t.dirs[tri[e]], t.dirs[tri[(e + 1) % 3]]));
    }
    bool pole = contains(i, zenith);
    for (int v : tri) pole = pole || t.dirs[v].z() > 1 - 1e-12;
    if (pole) zmax = 1;
    const double pad = 1e-9;
    const double th0 = std::max(0.0, std::acos(std::min(1.0, zmax)) - pad);
    const double th1 = std::acos(std::max(0.0, zmin)) + pad;
    int r0, r1, c0, c1, dummy;
    cell_of(th0, 0, &r0, &dummy);
    cell_of(th1, 0, &r1, &dummy);
    int ncols;
    if (pole) {
      c0 = 0, ncols = cols_;
    } else {
      const double pa = phi_of(t.dirs[tri[0]]);
      double lo = 0, hi = 0;
      for (int e = 1; e < 3; ++e) {
        double dphi = phi_of(t.dirs[tri[e]]) - pa;
        if (dphi > M_PI) dphi -= 2 * M_PI;
        if (dphi <= -M_PI) dphi += 2 * M_PI;
        lo = std::min(lo, dphi), hi = std::max(hi, dphi);
      }
      double p0 = pa + lo - pad, p1 = pa + hi + pad;
      c0 = static_cast<int>(std::floor(p0 / (2 * M_PI) * cols_));
      c1 = static_cast<int>(std::floor(p1 / (2 * M_PI) * cols_));
      ncols = std::min(cols_, c1 - c0 + 1);
    }
    for (int r = r0; r <= r1; ++r)
      for (int k = 0; k < ncols; ++k)
        cells[static_cast<size_t>(r) * cols_ + (((c0 + k) % cols_) + cols_) % cols_].push_back(i);
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c) cell_start_[c + 1] = cell_start_[c] + static_cast<int>(cells[c].size());
  cell_items_.reserve(cell_start_.back());
  for (const auto& c : cells) cell_items_.insert(cell_items_.end(), c.begin(), c.end());
}

int Locator::cell_of(double theta, double phi, int* row, int* col) const {
  int r = static_cast<int>(theta / (M_PI / 2) * rows_);
  int c = static_cast<int>(phi / (2 * M_PI) * cols_);
  r = std::clamp(r, 0, rows_ - 1);
  c = std::clamp(c, 0, cols_ - 1);
  *row = r, *col = c;
  return r * cols_ + c;
}

bool Locator::contains(int i, const Vec3& d) const {
  const Vec3* n = &edge_normals_[3 * static_cast<size_t>(i)];
  return n[0].dot(d) >= -kInsideTolRad && n[1].dot(d) >= -kInsideTolRad && n[2].dot(d) >= -kInsideTolRad &&
         d.dot(t_.circumcentre[i]) > 0;
}

int Locator::find(const Vec3& d) const {
  int r, c;
  const int cell = cell_of(theta_of(d), phi_of(d), &r, &c);
  for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
    if (contains(cell_items_[k], d)) return cell_items_[k];
  return -1;
}

int Locator::find_brute_force(const Vec3& d) const {
  for (int i = 0; i < static_cast<int>(t_.tris.size()); ++i)
    if (contains(i, d)) return i;
  return -1;
}

}  // namespace rf
