// The projection error of paper section 8.2, Eq. 7: the squared residual of I_i after least-squares projection
// onto the span of its one-ring's images, computed from inner products so that an iteration reuses them.
#pragma once
#include <Eigen/Core>

namespace rf {

struct ProjectionResult {
  double error = 0;  // ||I_i - sum_k mu_k I_k||^2 (>= 0)
  int rank = 0;      // dimension of the neighbours' span that was used
};

// G: k x k Gram matrix of the neighbour images, <I_a, I_b>; b: k inner products <I_k, I_i>; ii = <I_i, I_i>.
// Method: equilibrate (divide each image by its norm; black images span nothing and are dropped), take the
// eigen-decomposition of the equilibrated Gram matrix, keep the eigenvalues above rel_tol times the largest
// (a pseudo-inverse, so repeated or linearly dependent neighbours are harmless), and return
// ii * (1 - sum_j (u_j . b~)^2 / lambda_j), clamped at 0. With images scaled to unit norm the scale of each image
// (1e6 apart or not) does not matter. Error bound: the Gram entries carry a relative rounding error of about
// P * 2^-53 for P pixel values (summed in double from exact float products); the kept eigenvalues are at least
// rel_tol, so the result is within about (k + 1) * P * 2^-53 / rel_tol * ii of the exact projection error of the
// given images, and 0 when I_i lies in the span to that accuracy.
ProjectionResult projection_error(const Eigen::MatrixXd& G, const Eigen::VectorXd& b, double ii,
                                  double rel_tol = 1e-10);

}  // namespace rf
