#include "refine/projection.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace rf {

ProjectionResult projection_error(const Eigen::MatrixXd& G, const Eigen::VectorXd& b, double ii, double rel_tol) {
  ProjectionResult p;
  if (!(ii > 0)) return p;  // a black image is reproduced by anything
  std::vector<int> keep;
  for (int k = 0; k < G.rows(); ++k)
    if (G(k, k) > 0) keep.push_back(k);
  if (keep.empty()) {
    p.error = ii;
    return p;
  }
  const int n = static_cast<int>(keep.size());
  Eigen::MatrixXd Gn(n, n);
  Eigen::VectorXd bn(n);
  const double si = std::sqrt(ii);
  for (int a = 0; a < n; ++a) {
    const double da = std::sqrt(G(keep[a], keep[a]));
    bn(a) = b(keep[a]) / (da * si);
    for (int c = 0; c < n; ++c) Gn(a, c) = G(keep[a], keep[c]) / (da * std::sqrt(G(keep[c], keep[c])));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Gn);
  const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
  const double lmax = lambda(n - 1);
  double explained = 0;
  for (int j = n - 1; j >= 0; --j) {
    if (!(lambda(j) > rel_tol * lmax)) break;
    const double c = eig.eigenvectors().col(j).dot(bn);
    explained += c * c / lambda(j);
    ++p.rank;
  }
  p.error = ii * std::max(0.0, 1.0 - explained);
  return p;
}

}  // namespace rf
