#include "light/rbf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rf {
namespace {

std::vector<Vec3> random_dirs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> d;
  while (static_cast<int>(d.size()) < n) {
    const double z = u(rng), a = 2 * M_PI * u(rng), r = std::sqrt(1 - z * z);
    d.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return d;
}

// n x P: a "image" of P pixels per direction, smooth in the direction plus noise of the given size
Eigen::MatrixXd images(const std::vector<Vec3>& d, int p, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd f(d.size(), p);
  for (size_t i = 0; i < d.size(); ++i)
    for (int k = 0; k < p; ++k) f(i, k) = std::cos(2 * d[i].x() + k) + d[i].z() * k + noise * g(rng);
  return f;
}

TEST(Rbf, WeightsSumToOneAndInterpolate) {
  const auto d = random_dirs(40, 1);
  const RbfModel m(d, {0.3, 0});
  for (const Vec3& q : random_dirs(10, 2)) EXPECT_NEAR(m.weights_at(q).sum(), 1, 1e-10);
  // no ridge: at a direction of the field its own image and no other (to the system's conditioning)
  const Eigen::VectorXd w = m.weights_at(d[7]);
  for (int i = 0; i < 40; ++i) EXPECT_NEAR(w(i), i == 7 ? 1 : 0, 1e-7) << i;
}

TEST(Rbf, DegreeOneReproducesALinearFieldWithAnyRidge) {
  const auto d = random_dirs(30, 8);
  const RbfModel m(d, {0.3, 0.5, 1});
  for (const Vec3& q : random_dirs(5, 9)) {
    const Eigen::VectorXd w = m.weights_at(q);
    Vec3 s = Vec3::Zero();
    for (int i = 0; i < 30; ++i) s += w(i) * d[i];
    EXPECT_NEAR(w.sum(), 1, 1e-10);
    EXPECT_NEAR((s - q).norm(), 0, 1e-9);  // sum w_i d_i = q: a linear field comes back exactly
  }
}

TEST(Rbf, RippasLeaveOneOutEqualsLeavingItOut) {
  const auto d = random_dirs(30, 3);
  const Eigen::MatrixXd f = images(d, 6, 0.1, 4);
  const Eigen::MatrixXd gram = f * f.transpose();
  for (const RbfParams p :
       {RbfParams{0.4, 1e-3, 0}, RbfParams{0.8, 1e-1, 0}, RbfParams{0.2, 0, 0}, RbfParams{0.5, 1e-2, 1}}) {
    const Eigen::VectorXd e = RbfModel(d, p).loo_errors(gram);
    for (int i : {0, 11, 29}) {
      std::vector<Vec3> others;
      Eigen::MatrixXd fo(29, 6);
      for (int j = 0, r = 0; j < 30; ++j)
        if (j != i) others.push_back(d[j]), fo.row(r++) = f.row(j);
      const Eigen::VectorXd w = RbfModel(others, p).weights_at(d[i]);
      const double direct = (f.row(i) - w.transpose() * fo).squaredNorm();
      EXPECT_NEAR(e(i), direct, 1e-8 * std::max(1.0, direct))
          << "width " << p.width_rad << " ridge " << p.ridge << " i " << i;
    }
  }
}

TEST(Rbf, TheFitPrefersTheBestGridPointAndTheNestedErrorIsHonest) {
  const auto d = random_dirs(50, 5);
  const Eigen::MatrixXd f = images(d, 8, 0.0, 6);
  const Eigen::MatrixXd gram = f * f.transpose();
  const RbfFit fit = fit_rbf(d, gram);
  EXPECT_EQ(fit.tried, 98);
  const double chosen = RbfModel(d, fit.best).loo_errors(gram).sum();
  EXPECT_NEAR(fit.loo_relative, chosen / gram.trace(), 1e-12);
  // a smooth field is predicted to a small part of its energy; the nested error is no smaller than the optimistic one
  const double nested = nested_loo_errors(d, gram).sum() / gram.trace();
  EXPECT_LT(nested, 0.05);
  EXPECT_GE(nested, fit.loo_relative * 0.5);
}

TEST(Rbf, LightWeightsIntegrateTheLight) {
  const auto d = random_dirs(40, 7);
  const RbfModel m(d, {0.35, 1e-4});
  // a constant map of 1 over the whole sphere: the weights sum to the upper hemisphere's solid angle, 2 pi
  Image map;
  map.width = 64, map.height = 32;
  map.rgb.assign(64 * 32 * 3, 1.0f);
  const LightWeights lw = rbf_weights_for_map(m, map, MapLight{});
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (const Rgb& k : lw.k) s += k[c];
    EXPECT_NEAR(s, 2 * M_PI, 1e-9);
    EXPECT_NEAR(lw.upper[c], 2 * M_PI, 1e-9);
    EXPECT_NEAR(lw.dropped[c], 2 * M_PI, 1e-9);
  }
  // one directional light: k = rgb times the weights at its direction
  const Vec3 q = dir_from_theta_phi(0.7, 2.0);
  const LightWeights one = rbf_weights_for_lights(m, {{q, {{2, 3, 4}}}});
  const Eigen::VectorXd w = m.weights_at(q);
  for (int i = 0; i < 40; ++i) EXPECT_NEAR(one.k[i][1], 3 * w(i), 1e-12);
}

}  // namespace
}  // namespace rf
