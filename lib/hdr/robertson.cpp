#include "hdr/robertson.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rf {

double robertson_weight(int z) {
  static const std::array<double, kCodes> table = [] {
    std::array<double, kCodes> w{};
    const double q = (kCodes - 1) / 4.0, e4 = std::exp(4.0);
    const double scale = e4 / (e4 - 1), shift = 1 / (1 - e4);
    for (int i = 0; i < kCodes; ++i) {
      const double v = i / q - 2;
      w[i] = std::max(0.0, scale * std::exp(-v * v) + shift);
    }
    w[0] = w[kCodes - 1] = 0;
    return w;
  }();
  return table[z];
}

Response linear_response() {
  Response r;
  for (auto& ch : r.inv)
    for (int z = 0; z < kCodes; ++z) ch[z] = z / 128.0;
  return r;
}

namespace {

// Robertson's estimator x = sum w t v / sum w t^2 for any kind of frame. `sample(i, k)` gives frame i's value
// v = f^-1(z) at sample k (pixel * 3 + channel), its weight and whether it is clipped. A pixel with no weight in
// any frame takes the shortest exposure's estimate when it clips somewhere, else the longest's, and is counted.
template <typename Sample>
Image robertson_estimate(const std::vector<double>& t, int w, int h, const Sample& sample, MergeStats* stats) {
  if (t.empty()) throw Error("", "frames", "a bracket needs at least one frame");
  for (double x : t)
    if (!(x > 0)) throw Error("", "frames", "an exposure time must be positive");
  const size_t shortest = std::min_element(t.begin(), t.end()) - t.begin();
  const size_t longest = std::max_element(t.begin(), t.end()) - t.begin();
  Image out;
  out.width = w, out.height = h;
  out.rgb.assign(static_cast<size_t>(w) * h * 3, 0.f);
  long sat = 0, under = 0;
  const long n = static_cast<long>(w) * h;
#pragma omp parallel for schedule(static) reduction(+ : sat, under)
  for (long p = 0; p < n; ++p) {
    bool s = false, u = false;
    for (int c = 0; c < 3; ++c) {
      const size_t k = static_cast<size_t>(3 * p + c);
      double num = 0, den = 0;
      bool any_clipped = false;
      for (size_t i = 0; i < t.size(); ++i) {
        double v, wt;
        bool clipped;
        sample(i, k, &v, &wt, &clipped);
        num += wt * t[i] * v, den += wt * t[i] * t[i];
        any_clipped = any_clipped || clipped;
      }
      double x;
      if (den > 0) {
        x = num / den;
      } else {
        const size_t f = any_clipped ? shortest : longest;
        double v, wt;
        bool clipped;
        sample(f, k, &v, &wt, &clipped);
        x = v / t[f];
        (any_clipped ? s : u) = true;
      }
      out.rgb[k] = static_cast<float>(x);
    }
    sat += s, under += u;
  }
  if (stats) stats->pixels = n, stats->saturated = sat, stats->underexposed = under;
  return out;
}

// The frames' exposure times, once they are known to share one size (`image(f)` gives a frame's image).
template <typename F, typename GetImage>
std::vector<double> exposures_of(const std::vector<F>& frames, const GetImage& image) {
  if (frames.empty()) throw Error("", "frames", "a bracket needs at least one frame");
  std::vector<double> t;
  for (const auto& f : frames) {
    if (image(f)->width != image(frames[0])->width || image(f)->height != image(frames[0])->height)
      throw Error("", "frames", "the frames differ in size");
    t.push_back(f.exposure_s);
  }
  return t;
}

}  // namespace

Image merge_robertson(const std::vector<Frame>& frames, const Response& r, MergeStats* stats) {
  const std::vector<double> t = exposures_of(frames, [](const Frame& f) { return f.codes; });
  return robertson_estimate(
      t, frames[0].codes->width, frames[0].codes->height,
      [&](size_t i, size_t k, double* v, double* w, bool* clipped) {
        const int z = frames[i].codes->rgb[k];
        *v = r.inv[k % 3][z], *w = robertson_weight(z), *clipped = z == kCodes - 1;
      },
      stats);
}

Image merge_linear(const std::vector<LinearFrame>& frames, MergeStats* stats) {
  const std::vector<double> t = exposures_of(frames, [](const LinearFrame& f) { return f.values; });
  return robertson_estimate(
      t, frames[0].values->width, frames[0].values->height,
      [&](size_t i, size_t k, double* v, double* w, bool* clipped) {
        *v = frames[i].values->rgb[k];
        *clipped = *v >= 0.995 * frames[i].saturation;
        *w = *clipped || !(*v > 0) ? 0 : 1;
      },
      stats);
}

namespace {

// Pool-adjacent-violators: the non-decreasing sequence nearest to v in weighted least squares.
void make_monotone(std::array<double, kCodes>& v, const std::array<double, kCodes>& weight) {
  std::vector<double> val, wt;
  std::vector<int> len;
  for (int i = 0; i < kCodes; ++i) {
    val.push_back(v[i]), wt.push_back(std::max(weight[i], 1e-9)), len.push_back(1);
    while (val.size() > 1 && val[val.size() - 2] > val.back()) {
      const double w2 = wt.back(), v2 = val.back();
      const int l2 = len.back();
      val.pop_back(), wt.pop_back(), len.pop_back();
      val.back() = (val.back() * wt.back() + v2 * w2) / (wt.back() + w2);
      wt.back() += w2, len.back() += l2;
    }
  }
  int i = 0;
  for (size_t b = 0; b < val.size(); ++b)
    for (int k = 0; k < len[b]; ++k) v[i++] = val[b];
}

// The measured values of codes 1..254 made into a response: codes that never occur linear between those that do
// (through 0 below, the last slope above), non-decreasing (pool-adjacent-violators weighted by pixel counts),
// normalised at mid-grey. Codes 0 and 255 are not measurements (a code-0 pixel's exposure is anything below
// f^-1(0.5)); left in the update they pool with their neighbours and grow without bound: f^-1(0) = 0 and
// f^-1(255) continues the last slope (only the merge's fallback for pixels saturated everywhere reads it).
void finish_curve(std::array<double, kCodes>& inv, const std::array<double, kCodes>& count) {
  std::vector<int> seen;
  for (int z = 1; z < kCodes - 1; ++z)
    if (count[z] > 0) seen.push_back(z);
  if (seen.size() < 2) throw Error("", "frames", "too few distinct codes to recover a response");
  for (int z = 1; z < kCodes - 1; ++z) {
    if (count[z] > 0) continue;
    auto hi = std::lower_bound(seen.begin(), seen.end(), z);
    if (hi == seen.begin()) {
      inv[z] = inv[*hi] * z / *hi;
    } else if (hi == seen.end()) {
      const int a = seen[seen.size() - 2], b = seen.back();
      inv[z] = inv[b] + (inv[b] - inv[a]) / (b - a) * (z - b);
    } else {
      const int a = *(hi - 1), b = *hi;
      inv[z] = inv[a] + (inv[b] - inv[a]) * (z - a) / (b - a);
    }
  }
  std::array<double, kCodes> w = count;
  inv[0] = 0, w[0] = 0;
  inv[kCodes - 1] = inv[kCodes - 2], w[kCodes - 1] = 0;
  make_monotone(inv, w);
  for (double& v : inv) v = std::max(v, 0.0);  // an exposure is not negative (a smooth curve may dip below 0)
  inv[0] = 0;
  inv[kCodes - 1] = inv[kCodes - 2] + std::max(0.0, inv[kCodes - 2] - inv[kCodes - 3]);
  const double mid = inv[128];
  if (!(mid > 0)) throw Error("", "frames", "the response at mid-grey came out zero: are the frames all black?");
  for (double& v : inv) v /= mid;
}

}  // namespace

Calibration calibrate_robertson(const std::vector<std::vector<Frame>>& brackets, int max_iterations, double tol,
                                double smoothness) {
  Calibration cal;
  cal.response = linear_response();
  cal.smoothness = smoothness;
  // Only pixels with a usable code somewhere (a positive denominator) carry a measurement. Pixels saturated or
  // black in every frame have no x in Robertson's estimator; the merge's fallback would feed codes 0 and 255 back
  // into the update as a loop of their own (its eigenvalue exceeds the response's), so they take no part here.
  std::array<std::array<double, kCodes>, 3> count{};
  auto usable = [](const std::vector<Frame>& b, long p, int c) {
    for (const auto& f : b)
      if (robertson_weight(f.codes->rgb[3 * p + c]) > 0) return true;
    return false;
  };
  for (const auto& b : brackets) {
    const long n = static_cast<long>(b[0].codes->width) * b[0].codes->height;
    for (long p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c)
        if (usable(b, p, c))
          for (const auto& f : b) count[c][f.codes->rgb[3 * p + c]] += 1;
  }
  for (int c = 0; c < 3; ++c) {
    for (int z = 0; z < kCodes; ++z) cal.codes_seen[c] += count[c][z] > 0;
    if (cal.codes_seen[c] < 3) throw Error("", "frames", "too few distinct codes to recover a response");
  }
  // 1. Robertson's fixed point in one step. His update is linear in f^-1: every x_j is a linear combination of
  //    f^-1 values (x_j = sum_i w t_i f^-1(z_ij) / sum_i w t_i^2), so the update is g <- M g with M = N^-1 C
  //    (N: pixels per code), and normalising at mid-grey makes the iteration the power method for M's dominant
  //    eigenvector: it converges as slowly as the ratio of M's two largest eigenvalues. Take that eigenvector
  //    directly (a 256 x 256 eigenproblem; codes 0 and 255 have zero columns: weight 0).
  std::array<Eigen::MatrixXd, 3> update;  // M per channel: Robertson's update g <- M g
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd& C = update[c];
    C = Eigen::MatrixXd::Zero(kCodes, kCodes);
    for (const auto& b : brackets) {
      const long n = static_cast<long>(b[0].codes->width) * b[0].codes->height;
      const int nf = static_cast<int>(b.size());
      std::vector<int> z(nf);
      std::vector<double> coef(nf);
      for (long p = 0; p < n; ++p) {
        double D = 0;
        for (int i = 0; i < nf; ++i) {
          z[i] = b[i].codes->rgb[3 * p + c];
          coef[i] = robertson_weight(z[i]) * b[i].exposure_s;
          D += coef[i] * b[i].exposure_s;
        }
        if (!(D > 0)) continue;
        for (int k = 0; k < nf; ++k) coef[k] /= D;
        for (int i = 0; i < nf; ++i)
          for (int k = 0; k < nf; ++k)
            if (coef[k] != 0) C(z[i], z[k]) += b[i].exposure_s * coef[k];
      }
    }
    // The smoothness prior: each update's curve is the one nearest the update in the pixel counts' weights with
    // `smoothness` x the squared second differences added (codes 1..254): g <- S M g, S = (N + s D2'D2)^-1 N.
    // M = N^-1 C, so S M = (N + s D2'D2)^-1 C: one solve with a pentadiagonal matrix.
    if (smoothness > 0) {
      constexpr int k = kCodes - 2;
      std::vector<Eigen::Triplet<double>> a;
      for (int j = 0; j < k; ++j) a.emplace_back(j, j, count[c][j + 1]);
      for (int j = 0; j + 2 < k; ++j) {
        const double d[3] = {1, -2, 1};
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) a.emplace_back(j + p, j + q, smoothness * d[p] * d[q]);
      }
      Eigen::SparseMatrix<double> A(k, k);
      A.setFromTriplets(a.begin(), a.end());
      const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
      const Eigen::MatrixXd inner = ldlt.solve(C.block(1, 0, k, kCodes));
      C.setZero();
      C.block(1, 0, k, kCodes) = inner;
    } else {
      for (int m = 0; m < kCodes; ++m)
        if (count[c][m] > 0) C.row(m) /= count[c][m];
    }
    // The dominant eigenvector without a full eigensolver (0.1-0.3 s per channel at 256 x 256): its eigenvalue
    // from the power method (the Rayleigh quotient settles long before the vector does), then inverse iteration
    // just above it, which converges to its eigenvector in a few steps.
    Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(kCodes, 0, kCodes - 1) / 128.0;
    double lambda = 0;
    for (int it = 0; it < 300; ++it) {
      const Eigen::VectorXd mg = C * g;
      lambda = g.dot(mg) / g.dot(g);
      g = mg / mg.norm();
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(C - (lambda * (1 + 1e-9) + 1e-12) *
                                                          Eigen::MatrixXd::Identity(kCodes, kCodes));
    Eigen::VectorXd e = g;
    for (int it = 0; it < 6; ++it) {
      e = lu.solve(e);
      e /= e.norm();
    }
    if (e.sum() < 0) e = -e;
    // A response is positive (the Perron vector of this non-negative M). When the largest eigenvalue is not
    // simple (exposures in equal steps: warps periodic in log exposure fit as well), inverse iteration may land on
    // a mixture that is not; keep the power method's vector then, which is Robertson's own iteration from a
    // linear start.
    if (e(128) > 0 && e.minCoeff() > -1e-9 * e.maxCoeff()) g = e;
    for (int m = 0; m < kCodes; ++m) cal.response.inv[c][m] = g(m);  // normalised by finish_curve below
  }
  // 2. Robertson's own update, f^-1(m) = the mean of t_i x_j over the pixels with code m, is M g: iterate it (on
  //    the 256 x 256 matrix, not the pixels) with the curve kept finite, monotone and normalised, until it moves
  //    f^-1 by less than `tol` on every code that occurs: the convergence test.
  // With the prior every code 1..254 has a value (unseen ones from their neighbours): none is interpolated, and
  // the unseen ones weigh next to nothing in the monotone fit.
  std::array<std::array<double, kCodes>, 3> weight = count;
  if (smoothness > 0)
    for (auto& f : weight)
      for (int z = 1; z < kCodes - 1; ++z) f[z] = std::max(f[z], 1e-6);
  for (int c = 0; c < 3; ++c) finish_curve(cal.response.inv[c], weight[c]);
  for (cal.iterations = 1; cal.iterations <= max_iterations; ++cal.iterations) {
    double change = 0;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Map<const Eigen::VectorXd> g(cal.response.inv[c].data(), kCodes);
      const Eigen::VectorXd mg = update[c] * g;
      std::array<double, kCodes> next = cal.response.inv[c];
      for (int z = 1; z < kCodes - 1; ++z)
        if (weight[c][z] > 0) next[z] = mg(z);
      finish_curve(next, weight[c]);
      for (int z = 1; z < kCodes - 1; ++z)
        if (count[c][z] > 0) change = std::max(change, std::abs(next[z] - cal.response.inv[c][z]));
      cal.response.inv[c] = next;
    }
    cal.change = change;
    if (change < tol) {
      cal.converged = true;
      break;
    }
  }
  cal.iterations = std::min(cal.iterations, max_iterations);
  return cal;
}

}  // namespace rf
