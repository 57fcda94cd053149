// Beyond the paper: an interpolating Gaussian radial basis function over the light directions, for sparse real
// captures (RTI domes of 40-80 lights) where barycentric interpolation over a coarse triangulation is beaten. The
// field at d is sum_i w_i(d) I_i with
//   [K P; P^T 0] [w; mu] = [phi(d); p(d)],   K = Phi + ridge I,   Phi_ij = phi_i(d_j),   phi_i(d) = exp(-(angle(d, d_i)
//   / width)^2),
// P's rows p(d_i) = (1) or (1, x, y, z): the weights sum to one (a constant field is reproduced; with degree 1, a
// linear one too) and, with no ridge, the images are interpolated. Width
// and ridge are chosen on the capture itself by leave-one-out (Rippa's closed form, from the images' inner products
// alone), and the error of that choice by a nested leave-one-out (the light left out takes no part in choosing).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "light/target.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct RbfParams {
  double width_rad = 0;
  double ridge = 0;
  int degree = 0;  // the polynomial beside the kernels: 0, a constant; 1, also x, y, z (Lambertian shading is linear in
                   // the light direction, so degree 1 reproduces an unshadowed matte surface exactly)
};

class RbfModel {
 public:
  // Refused (rf::Error) when the system is singular for these directions and parameters. `angles`: the n x n
  // angles between the directions, when already known (the fit tries many parameters on one set).
  RbfModel(const std::vector<Vec3>& dirs, RbfParams p, const Eigen::MatrixXd* angles = nullptr);
  int size() const { return static_cast<int>(dirs_.size()); }
  const RbfParams& params() const { return p_; }
  const std::vector<Vec3>& dirs() const { return dirs_; }
  double phi(const Vec3& a, const Vec3& b) const;
  // The n weights at d; they sum to one.
  Eigen::VectorXd weights_at(const Vec3& d) const;
  // The polynomial terms at d: (1) or (1, x, y, z).
  int terms() const { return q_; }
  void poly(const Vec3& d, double* out) const;
  // The n weights of a light: w(d) integrated against the light, given rhs = sum over the light of L dw [phi(d); p(d)]
  // (an (n + q)-vector per channel).
  Eigen::VectorXd weights_of(const Eigen::VectorXd& rhs) const;
  // Leave-one-out: the squared residual of predicting each image from the others, with G the n x n inner products
  // <I_i, I_j> of the images (Rippa: residual_i = c_i / (A^-1)_ii, c = A^-1 [I; 0]).
  Eigen::VectorXd loo_errors(const Eigen::MatrixXd& gram) const;

 private:
  std::vector<Vec3> dirs_;
  RbfParams p_;
  Eigen::MatrixXd inverse_;  // (n + q) x (n + q): the inverse of the augmented system (q = 1 or 4 polynomial terms)
  int q_ = 1;
};

struct RbfFit {
  RbfParams best;
  double loo_relative = 0;  // total leave-one-out error of the best / total image energy (optimistic: chosen on it)
  int tried = 0;            // parameter pairs tried (those with a singular system are skipped)
};
// The parameters with the least total leave-one-out error over a grid: widths of 0.5 to 4 times the median
// nearest-neighbour angle, ridges 1e-6 to 1, degree 0 and 1 (the images' energy is about 1 per unit of the kernel's
// peak: a ridge of 1 smooths strongly). `gram`: n x n inner products of the images.
RbfFit fit_rbf(const std::vector<Vec3>& dirs, const Eigen::MatrixXd& gram);
// Nested leave-one-out: each image predicted by the model fitted (fit_rbf) on the others alone; per image.
Eigen::VectorXd nested_loo_errors(const std::vector<Vec3>& dirs, const Eigen::MatrixXd& gram);

// k_i of an environment map or of directional lights under the RBF: sum over the light of L_c dw w_i(d), the light
// below the horizon dropped (as for barycentric weights).
// The RBF scheme-fit wrote (rf/scheme/1) for the field of `t`: refused if it was fitted to another field (its ids).
RbfModel read_rbf(const std::string& path, const Triangulation& t);
// {"file", "width_rad", "ridge", "degree"}: what a manifest made with it records.
json rbf_record(const std::string& path, const RbfModel& m);

LightWeights rbf_weights_for_map(const RbfModel& m, const Image& map, const MapLight& how);
LightWeights rbf_weights_for_lights(const RbfModel& m, const std::vector<DirectionalLight>& lights);

// The interpolation weights at query directions (rf/lambda/1): each query's (at most three) vertices and lambda
// (Eq. 11-13) and whether it fell in a triangle or on the rim's arc, or with `rbf`, every direction's RBF weight.
// ids: the queries' own (may be empty).
json lambda_document(const Locator& loc, Scheme scheme, const RbfModel* rbf, const std::vector<Vec3>& dirs,
                     const std::vector<int>& ids);

}  // namespace rf
