#include "refine/error_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace rf {

std::optional<std::array<double, 4>> fit_error_model(const std::vector<ErrorModelRow>& rows, size_t min_rows) {
  std::vector<std::array<double, 4>> logs;
  for (const auto& r : rows)
    if (r.loo > 0 && r.solid_angle > 0 && r.energy > 0 && r.found > 0)
      logs.push_back({std::log(r.loo), std::log(r.solid_angle), std::log(r.energy), std::log(r.found)});
  if (logs.size() < min_rows || logs.empty()) return std::nullopt;
  const Eigen::Index n = static_cast<Eigen::Index>(logs.size());
  Eigen::VectorXd y(n);
  for (Eigen::Index q = 0; q < n; ++q) y(q) = logs[q][3];
  std::optional<std::array<double, 4>> best;
  double best_residual = std::numeric_limits<double>::infinity();
  for (int subset = 7; subset >= 0; --subset) {  // bit k: slope k free; all free first
    std::vector<int> free;
    for (int k = 0; k < 3; ++k)
      if (subset & (1 << k)) free.push_back(k);
    Eigen::MatrixXd A(n, 1 + free.size());
    for (Eigen::Index q = 0; q < n; ++q) {
      A(q, 0) = 1;
      for (size_t f = 0; f < free.size(); ++f) A(q, 1 + f) = logs[q][free[f]];
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(y);
    std::array<double, 4> c{x(0), 0, 0, 0};
    bool feasible = true;
    for (size_t f = 0; f < free.size(); ++f) c[1 + free[f]] = x(1 + f), feasible = feasible && x(1 + f) >= 0;
    if (!feasible) continue;
    const double residual = (A * x - y).squaredNorm();
    if (residual < best_residual) best_residual = residual, best = c;
  }
  return best;
}

double model_error(const std::array<double, 4>& c, double loo, double solid_angle, double energy) {
  return std::exp(c[0]) * std::pow(loo, c[1]) * std::pow(solid_angle, c[2]) * std::pow(energy, c[3]) * solid_angle;
}

}  // namespace rf
