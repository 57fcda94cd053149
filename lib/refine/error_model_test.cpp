#include "refine/error_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace rf {
namespace {

// rows whose log error is exactly c0 + c1 log loo + c2 log Ω + c3 log E, over features spread by a fixed rule
std::vector<ErrorModelRow> exact_rows(const std::array<double, 4>& c, int n) {
  std::vector<ErrorModelRow> rows;
  for (int q = 0; q < n; ++q) {
    const double loo = std::exp(std::sin(1.3 * q) * 3), om = std::exp(-4 + std::cos(0.7 * q)),
                 e = std::exp(std::sin(0.31 * q * q));
    rows.push_back({loo, om, e, std::exp(c[0] + c[1] * std::log(loo) + c[2] * std::log(om) + c[3] * std::log(e))});
  }
  return rows;
}

TEST(ErrorModel, RecoversTheSlopesOfExactRows) {
  const std::array<double, 4> c{-1.5, 0.2, 0.45, 0.75};
  const auto fit = fit_error_model(exact_rows(c, 60), 48);
  ASSERT_TRUE(fit.has_value());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((*fit)[k], c[k], 1e-9) << k;
}

TEST(ErrorModel, ANegativeSlopeIsHeldAtZeroAndTheOthersRefitted) {
  // the error falls with energy in these rows: that slope is held at 0, and the other two are the plain least squares
  // without the energy (computed here directly)
  const auto rows = exact_rows({-1.0, 0.5, 1.0, -0.8}, 60);
  const auto fit = fit_error_model(rows, 48);
  ASSERT_TRUE(fit.has_value());
  Eigen::MatrixXd A(60, 3);
  Eigen::VectorXd y(60);
  for (int q = 0; q < 60; ++q) {
    A.row(q) << 1, std::log(rows[q].loo), std::log(rows[q].solid_angle);
    y(q) = std::log(rows[q].found);
  }
  const Eigen::VectorXd direct = A.colPivHouseholderQr().solve(y);
  ASSERT_GE(direct(1), 0.0);
  ASSERT_GE(direct(2), 0.0);
  EXPECT_EQ((*fit)[3], 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR((*fit)[k], direct(k), 1e-9) << k;
}

TEST(ErrorModel, TooFewUsableRowsGiveNoModel) {
  auto rows = exact_rows({0, 1, 1, 0}, 50);
  for (int q = 0; q < 5; ++q) rows[q].found = 0;  // an insertion that found no error at all: no log, left out
  EXPECT_FALSE(fit_error_model(rows, 48).has_value());
  EXPECT_TRUE(fit_error_model(rows, 45).has_value());
  EXPECT_FALSE(fit_error_model({}, 0).has_value());
}

TEST(ErrorModel, DegenerateFeaturesStayFinite) {
  // every row the same triangle: only the intercept is determined; slopes come out finite and >= 0
  std::vector<ErrorModelRow> rows(64, ErrorModelRow{2.0, 0.01, 5.0, 0.3});
  const auto fit = fit_error_model(rows, 48);
  ASSERT_TRUE(fit.has_value());
  for (double v : *fit) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(model_error(*fit, 2.0, 0.01, 5.0), 0.3 * 0.01, 1e-12);
}

TEST(ErrorModel, ModelErrorIsThePredictionTimesTheSolidAngle) {
  const std::array<double, 4> c{-1.0, 1.0, 1.0, 0.0};  // loo-area2's ranking, scaled by e^-1
  EXPECT_NEAR(model_error(c, 3.0, 0.02, 7.0), std::exp(-1.0) * 3.0 * 0.02 * 0.02, 1e-15);
  EXPECT_EQ(model_error({0, 0.5, 1, 0.7}, 0.0, 0.02, 7.0), 0.0);      // no leave-one-out error, no ranking error
  EXPECT_EQ(model_error({0, 0, 1, 0}, 0.0, 0.02, 7.0), 0.02 * 0.02);  // a zero slope: the feature does not count
}

}  // namespace
}  // namespace rf
