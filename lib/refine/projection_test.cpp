#include "refine/projection.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace rf {
namespace {

// Images as columns of a P x k matrix; the exact projection error by a rank-revealing QR on the pixels.
double exact_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& x) {
  if (A.cols() == 0) return x.squaredNorm();
  const Eigen::VectorXd mu = A.colPivHouseholderQr().solve(x);
  return (x - A * mu).squaredNorm();
}
ProjectionResult from_pixels(const Eigen::MatrixXd& A, const Eigen::VectorXd& x) {
  return projection_error(A.transpose() * A, A.transpose() * x, x.squaredNorm());
}

Eigen::MatrixXd random(int p, int k, unsigned seed) {
  std::srand(seed);
  return Eigen::MatrixXd::Random(p, k).cwiseAbs();  // images are non-negative
}

TEST(Projection, MatchesQrOnGenericImages) {
  const Eigen::MatrixXd A = random(3000, 6, 1);
  const Eigen::VectorXd x = random(3000, 1, 2).col(0);
  const ProjectionResult p = from_pixels(A, x);
  EXPECT_EQ(p.rank, 6);
  EXPECT_NEAR(p.error, exact_error(A, x), 1e-9 * x.squaredNorm());
}

TEST(Projection, ImageInTheSpanHasNoError) {
  const Eigen::MatrixXd A = random(3000, 5, 3);
  const Eigen::VectorXd x = 0.3 * A.col(0) + 2.0 * A.col(3);
  EXPECT_NEAR(from_pixels(A, x).error, 0.0, 1e-12 * x.squaredNorm());
  // the image itself among its neighbours
  EXPECT_NEAR(from_pixels(A, A.col(2)).error, 0.0, 1e-12 * A.col(2).squaredNorm());
}

TEST(Projection, RepeatedAndDependentNeighbours) {
  Eigen::MatrixXd A = random(2000, 5, 4);
  A.col(4) = A.col(1);                          // a neighbour repeated twice
  A.col(3) = 0.5 * A.col(0) + 0.25 * A.col(2);  // linearly dependent
  const Eigen::VectorXd x = random(2000, 1, 5).col(0);
  const ProjectionResult p = from_pixels(A, x);
  EXPECT_EQ(p.rank, 3);
  EXPECT_NEAR(p.error, exact_error(A.leftCols(3), x), 1e-9 * x.squaredNorm());
}

TEST(Projection, BlackImages) {
  Eigen::MatrixXd A = random(500, 3, 6);
  A.col(1).setZero();
  const Eigen::VectorXd x = random(500, 1, 7).col(0);
  Eigen::MatrixXd B(500, 2);
  B << A.col(0), A.col(2);
  EXPECT_NEAR(from_pixels(A, x).error, exact_error(B, x), 1e-9 * x.squaredNorm());
  EXPECT_EQ(from_pixels(A, Eigen::VectorXd::Zero(500)).error, 0.0);  // a black image: nothing to explain
  EXPECT_NEAR(from_pixels(Eigen::MatrixXd::Zero(500, 3), x).error, x.squaredNorm(), 1e-12 * x.squaredNorm());
}

TEST(Projection, ScalesMillionsApart) {
  Eigen::MatrixXd A = random(2000, 4, 8);
  A.col(0) *= 1e6;
  A.col(2) *= 1e-6;
  const Eigen::VectorXd x = 1e3 * random(2000, 1, 9).col(0);
  const ProjectionResult p = from_pixels(A, x);
  EXPECT_EQ(p.rank, 4);
  EXPECT_NEAR(p.error, exact_error(A, x), 1e-8 * x.squaredNorm());
  const Eigen::VectorXd y = 1e-6 * A.col(0) + 1e6 * A.col(2);  // in the span, terms of equal weight
  EXPECT_NEAR(from_pixels(A, y).error, 0.0, 1e-10 * y.squaredNorm());
}

TEST(Projection, HalfFloatImages) {
  // Images stored as half floats (11-bit significand): the error is that of the rounded images, no worse.
  Eigen::MatrixXd A = random(1000, 4, 10);
  const Eigen::VectorXd x = A.col(0) * 0.7 + A.col(1) * 0.3;
  auto to_half = [](double v) { return std::ldexp(std::round(std::ldexp(v, 11)), -11); };
  Eigen::MatrixXd Ah = A.unaryExpr(to_half);
  const Eigen::VectorXd xh = x.unaryExpr(to_half);
  EXPECT_NEAR(from_pixels(Ah, xh).error, exact_error(Ah, xh), 1e-9 * xh.squaredNorm());
  EXPECT_LT(from_pixels(Ah, xh).error, 1e-6 * xh.squaredNorm());  // nearly in the span after rounding
}

}  // namespace
}  // namespace rf
