#include "sphere/fixed_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace rf {
namespace {

// Unit-interval double from 53 random bits: fully specified, unlike std::uniform_real_distribution.
struct Rng {
  uint64_t s;
  uint64_t next() {  // splitmix64
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

// Sums over j of 1/r and of -(p_i - q_j)/r^3 for q_j = (px, py, zsign*pz)[j], skipping j == skip.
// Eight fixed lanes, combined in a fixed order: the result is bitwise the same whatever vector width the
// CPU offers (sqrt and division are correctly rounded everywhere; contraction to FMA is off, see Makefile).
// Arrays are padded to a multiple of 8 with far-away points that contribute nothing but ~1e-150 to the energy.
constexpr int kLanes = 8;
__attribute__((target_clones("avx512f", "avx2", "default"))) void row_sums(const double* px, const double* py,
                                                                           const double* pz, int n_padded, double xi,
                                                                           double yi, double zi, double zsign, int skip,
                                                                           double out[4]) {
  double e[kLanes] = {}, gx[kLanes] = {}, gy[kLanes] = {}, gz[kLanes] = {};
  for (int j0 = 0; j0 < n_padded; j0 += kLanes) {
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) {
      const int j = j0 + k;
      const double dx = xi - px[j], dy = yi - py[j], dz = zi - zsign * pz[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double self = j == skip ? 1.0 : 0.0;  // arithmetic, not a branch, so the loop vectorises
      const double ir = (1.0 - self) / std::sqrt(r2 + self);
      const double ir3 = ir * ir * ir;
      e[k] += ir;
      gx[k] -= dx * ir3;
      gy[k] -= dy * ir3;
      gz[k] -= dz * ir3;
    }
  }
  double* acc[4] = {e, gx, gy, gz};
  for (int c = 0; c < 4; ++c) {
    double* a = acc[c];
    out[c] = ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
}

// Energy and gradient of the charges. Variables: x (3N, not necessarily unit); the charges sit at x_i / |x_i|.
// Each row i is summed by one thread in a fixed order, so the result does not depend on the thread count.
struct Charges {
  int n, n_padded;
  bool mirrored;
  std::vector<double> px, py, pz;  // normalised positions, structure of arrays, padded
  std::vector<double> row_e;       // energy of each row

  explicit Charges(int n_, bool mirrored_)
      : n(n_),
        n_padded((n_ + kLanes - 1) / kLanes * kLanes),
        mirrored(mirrored_),
        px(n_padded, 1e150),
        py(n_padded, 1e150),
        pz(n_padded, 1e150),
        row_e(n_) {}

  // max_force: largest tangential force on a charge; mean_radial: mean radial force (the force scale).
  // Returns +inf if a mirrored charge reached the horizon (infinite energy there).
  double eval(const std::vector<double>& x, std::vector<double>& g, double* max_force, double* mean_radial = nullptr) {
    for (int i = 0; i < n; ++i) {
      const double inv =
          1.0 / std::sqrt(x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1] + x[3 * i + 2] * x[3 * i + 2]);
      px[i] = x[3 * i] * inv;
      py[i] = x[3 * i + 1] * inv;
      pz[i] = x[3 * i + 2] * inv;
      if (mirrored && !(pz[i] > 0)) return std::numeric_limits<double>::infinity();
    }
    double fmax = 0;
    std::vector<double> radial_abs(n);
#pragma omp parallel for schedule(dynamic, 16) reduction(max : fmax)
    for (int i = 0; i < n; ++i) {
      const double xi = px[i], yi = py[i], zi = pz[i];
      double s[4];
      row_sums(px.data(), py.data(), pz.data(), n_padded, xi, yi, zi, 1.0, i, s);
      double e = s[0], gx = s[1], gy = s[2], gz = s[3];
      if (mirrored) {
        row_sums(px.data(), py.data(), pz.data(), n_padded, xi, yi, zi, -1.0, -1, s);
        e += s[0], gx = 2 * (gx + s[1]), gy = 2 * (gy + s[2]), gz = 2 * (gz + s[3]);
      } else {
        e *= 0.5;
      }
      row_e[i] = e;
      // Chain rule through the normalisation: keep the tangential part, divide by |x_i|.
      const double radial = gx * xi + gy * yi + gz * zi;
      radial_abs[i] = std::abs(radial);
      const double tx = gx - radial * xi, ty = gy - radial * yi, tz = gz - radial * zi;
      const double len = std::sqrt(x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1] + x[3 * i + 2] * x[3 * i + 2]);
      g[3 * i] = tx / len;
      g[3 * i + 1] = ty / len;
      g[3 * i + 2] = tz / len;
      fmax = std::max(fmax, std::sqrt(tx * tx + ty * ty + tz * tz));
    }
    if (max_force) *max_force = fmax;
    if (mean_radial) {
      double sum = 0;
      for (double r : radial_abs) sum += r;
      *mean_radial = sum / n;
    }
    double energy = 0;
    for (double e : row_e) energy += e;
    return energy;
  }
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Limited-memory BFGS with a backtracking Armijo line search.
struct Result {
  double energy, max_force;
  int iterations;
};
// Stops when the largest tangential force falls below rel_tol times the mean radial force (the force scale; below
// about 1e-8 of it the energy no longer resolves a decrease in double precision), or when no step decreases it.
Result minimise(Charges& ch, std::vector<double>& x, int max_iter, double rel_tol) {
  const size_t dim = x.size();
  const int m = 8;
  std::vector<std::vector<double>> S, Y;
  std::vector<double> rho;
  std::vector<double> g(dim), gn(dim), d(dim), xn(dim), q(dim);
  double fmax = 0, radial = 0;
  double f = ch.eval(x, g, &fmax, &radial);
  if (!std::isfinite(f)) throw Error("", "", "start configuration has a charge on the horizon");
  const double force_tol = rel_tol * radial;
  int it = 0;
  const double spacing = std::sqrt(4 * M_PI / (ch.mirrored ? 2 * ch.n : ch.n));
  for (; it < max_iter && fmax > force_tol; ++it) {
    // Two-loop recursion: d = -H g
    q = g;
    std::vector<double> alpha(S.size());
    for (int k = static_cast<int>(S.size()) - 1; k >= 0; --k) {
      alpha[k] = rho[k] * dot(S[k], q);
      for (size_t i = 0; i < dim; ++i) q[i] -= alpha[k] * Y[k][i];
    }
    double gamma;
    if (!S.empty()) {
      gamma = dot(S.back(), Y.back()) / dot(Y.back(), Y.back());
    } else {
      double gmax = 0;
      for (double v : g) gmax = std::max(gmax, std::abs(v));
      gamma = 0.05 * spacing / std::max(gmax, 1e-300);  // first step moves a charge by 5% of the spacing
    }
    for (size_t i = 0; i < dim; ++i) q[i] *= gamma;
    for (size_t k = 0; k < S.size(); ++k) {
      const double beta = rho[k] * dot(Y[k], q);
      for (size_t i = 0; i < dim; ++i) q[i] += S[k][i] * (alpha[k] - beta);
    }
    for (size_t i = 0; i < dim; ++i) d[i] = -q[i];
    double slope = dot(g, d);
    if (slope >= 0) {  // not a descent direction: restart from steepest descent
      S.clear(), Y.clear(), rho.clear();
      --it;
      continue;
    }
    double step = 1.0, fn = 0, fmax_n = 0;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls, step *= 0.5) {
      for (size_t i = 0; i < dim; ++i) xn[i] = x[i] + step * d[i];
      fn = ch.eval(xn, gn, &fmax_n);
      if (fn <= f + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;  // no further decrease within rounding: at equilibrium
    std::vector<double> s(dim), y(dim);
    for (size_t i = 0; i < dim; ++i) s[i] = xn[i] - x[i], y[i] = gn[i] - g[i];
    const double sy = dot(s, y);
    if (sy > 1e-300) {
      if (static_cast<int>(S.size()) == m) S.erase(S.begin()), Y.erase(Y.begin()), rho.erase(rho.begin());
      S.push_back(std::move(s)), Y.push_back(std::move(y)), rho.push_back(1.0 / sy);
    }
    x.swap(xn), g.swap(gn);
    f = fn, fmax = fmax_n;
  }
  return {f, fmax, it};
}

}  // namespace

double coulomb_energy(const std::vector<Vec3>& p) {
  double e = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) e += 1.0 / (p[i] - p[j]).norm();
  return e;
}

void nearest_neighbour_angles(const std::vector<Vec3>& dirs, double* min_rad, double* mean_rad) {
  const int n = static_cast<int>(dirs.size());
  std::vector<double> nn(n, M_PI);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double best = -2;
    for (int j = 0; j < n; ++j)
      if (j != i) best = std::max(best, dirs[i].dot(dirs[j]));
    // angle from the chord for accuracy at small separations
    double best_angle = M_PI;
    for (int j = 0; j < n; ++j)
      if (j != i && dirs[i].dot(dirs[j]) >= best - 1e-12)
        best_angle = std::min(best_angle, angle_between(dirs[i], dirs[j]));
    nn[i] = best_angle;
  }
  double mn = n > 1 ? M_PI : 0, sum = 0;
  for (double a : nn) mn = std::min(mn, a), sum += a;
  *min_rad = n > 1 ? mn : 0;
  *mean_rad = n > 1 ? sum / n : 0;
}

Pattern fixed_pattern(const PatternOptions& opt) {
  if (opt.mode == PatternMode::spiral) {
    if (opt.count < 2) throw Error("", "count", "needs at least 2 directions, got " + std::to_string(opt.count));
    Pattern p;
    p.directions = spiral_hemisphere(opt.count);
    nearest_neighbour_angles(p.directions, &p.min_nn_rad, &p.mean_nn_rad);
    return p;
  }
  const bool mirrored = opt.mode == PatternMode::hemisphere;
  const int n = mirrored ? opt.count : (opt.charges > 0 ? opt.charges : 2 * opt.count);
  if (n < 2) throw Error("", "count", "needs at least 2 charges, got " + std::to_string(n));
  Rng rng{opt.seed};
  std::vector<double> x(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double z = mirrored ? 1.0 - rng.uniform() : 1.0 - 2.0 * rng.uniform();  // hemisphere: z in (0, 1]
    const double phi = 2 * M_PI * rng.uniform();
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    x[3 * i] = s * std::cos(phi), x[3 * i + 1] = s * std::sin(phi), x[3 * i + 2] = z;
  }
  Charges ch(n, mirrored);
  Result r = minimise(ch, x, opt.max_iterations, opt.gradient_tol);

  Pattern p;
  p.charges = mirrored ? 2 * n : n;
  p.energy = r.energy;
  p.iterations = r.iterations;
  p.max_force = r.max_force;
  for (int i = 0; i < n; ++i) {
    Vec3 v(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    v.normalize();
    if (v.z() >= 0) p.directions.push_back(v);
  }
  std::sort(p.directions.begin(), p.directions.end(), [](const Vec3& a, const Vec3& b) {
    const double ta = theta_of(a), tb = theta_of(b);
    return ta != tb ? ta < tb : phi_of(a) < phi_of(b);
  });
  nearest_neighbour_angles(p.directions, &p.min_nn_rad, &p.mean_nn_rad);
  return p;
}

}  // namespace rf

namespace rf {
std::vector<Vec3> spiral_hemisphere(int n) {
  std::vector<Vec3> out;
  out.reserve(n);
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

std::vector<Vec3> horizon_ring(int density_n, int multiple) {
  const double spacing = std::sqrt(4 * M_PI / (std::sqrt(3.0) * density_n));
  const double elevation = std::sqrt(3.0) / 4 * spacing;
  const int fit = static_cast<int>(std::ceil(2 * M_PI * std::cos(elevation) / spacing));
  const int count = (fit + multiple - 1) / multiple * multiple;
  std::vector<Vec3> out;
  for (int k = 0; k < count; ++k) {
    const double phi = 2 * M_PI * (k + 0.5) / count;
    out.emplace_back(std::cos(elevation) * std::cos(phi), std::cos(elevation) * std::sin(phi), std::sin(elevation));
  }
  return out;
}
}  // namespace rf
