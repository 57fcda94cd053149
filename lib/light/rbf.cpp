#include "light/rbf.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

RbfModel::RbfModel(const std::vector<Vec3>& dirs, RbfParams p, const Eigen::MatrixXd* angles) : dirs_(dirs), p_(p) {
  const int n = size();
  if (n < 2) throw Error("", "rbf", "needs at least 2 directions");
  if (!(p.width_rad > 0) || !(p.ridge >= 0)) throw Error("", "rbf", "needs a width above 0 and a ridge of 0 or more");
  if (p.degree != 0 && p.degree != 1) throw Error("", "rbf", "degree is 0 or 1");
  q_ = p.degree == 0 ? 1 : 4;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + q_, n + q_);
  double pd[4];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double t = (angles ? (*angles)(i, j) : angle_between(dirs_[i], dirs_[j])) / p.width_rad;
      a(i, j) = std::exp(-t * t);
    }
    a(i, i) += p.ridge;
    poly(dirs_[i], pd);
    for (int k = 0; k < q_; ++k) a(i, n + k) = a(n + k, i) = pd[k];
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  if (!(lu.rcond() > 1e-13))
    throw Error("", "rbf",
                "the system is singular for width " + std::to_string(p.width_rad * 180 / M_PI) + " degrees and ridge " +
                    std::to_string(p.ridge));
  inverse_ = lu.inverse();
}

void RbfModel::poly(const Vec3& d, double* out) const {
  out[0] = 1;
  if (q_ == 4) out[1] = d.x(), out[2] = d.y(), out[3] = d.z();
}

double RbfModel::phi(const Vec3& a, const Vec3& b) const {
  const double t = angle_between(a, b) / p_.width_rad;
  return std::exp(-t * t);
}

Eigen::VectorXd RbfModel::weights_at(const Vec3& d) const {
  const int n = size();
  Eigen::VectorXd rhs(n + q_);
  for (int i = 0; i < n; ++i) rhs(i) = phi(dirs_[i], d);
  poly(d, rhs.data() + n);
  return weights_of(rhs);
}

Eigen::VectorXd RbfModel::weights_of(const Eigen::VectorXd& rhs) const {
  return (inverse_ * rhs).head(size());  // A is symmetric: w = A^-1 [phi; p], the first n entries
}

Eigen::VectorXd RbfModel::loo_errors(const Eigen::MatrixXd& gram) const {
  const int n = size();
  const Eigen::MatrixXd m = inverse_.topLeftCorner(n, n);  // c = M I (the images' coefficients)
  const Eigen::MatrixXd mg = m * gram;
  Eigen::VectorXd e(n);
  for (int i = 0; i < n; ++i) {
    const double c2 = mg.row(i).dot(m.row(i));  // ||c_i||^2 = (M G M^T)_ii
    const double d = inverse_(i, i);
    e(i) = std::max(0.0, c2) / (d * d);
  }
  return e;
}

namespace {

Eigen::MatrixXd angle_matrix(const std::vector<Vec3>& dirs) {
  const int n = static_cast<int>(dirs.size());
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = angle_between(dirs[i], dirs[j]);
  return a;
}

RbfFit fit_with(const std::vector<Vec3>& dirs, const Eigen::MatrixXd& angles, const Eigen::MatrixXd& gram) {
  const double s = median_nearest_angle_rad(dirs);
  RbfFit fit;
  double best = INFINITY;
  for (int degree : {0, 1})
    for (double wf : {0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0})
      for (double ridge : {1e-6, 1e-4, 1e-3, 1e-2, 1e-1, 0.3, 1.0}) {
        const RbfParams p{wf * s, ridge, degree};
        double e;
        try {
          e = RbfModel(dirs, p, &angles).loo_errors(gram).sum();
        } catch (const Error&) {
          continue;  // singular for these parameters
        }
        ++fit.tried;
        if (e < best) best = e, fit.best = p;
      }
  if (fit.tried == 0) throw Error("", "rbf", "every width and ridge gives a singular system (directions repeated?)");
  fit.loo_relative = gram.trace() > 0 ? best / gram.trace() : 0;
  return fit;
}

}  // namespace

RbfFit fit_rbf(const std::vector<Vec3>& dirs, const Eigen::MatrixXd& gram) {
  return fit_with(dirs, angle_matrix(dirs), gram);
}

Eigen::VectorXd nested_loo_errors(const std::vector<Vec3>& dirs, const Eigen::MatrixXd& gram) {
  const int n = static_cast<int>(dirs.size());
  const Eigen::MatrixXd angles = angle_matrix(dirs);
  Eigen::VectorXd e(n);
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < n; ++i) {
    std::vector<Vec3> others;
    std::vector<int> idx;
    for (int j = 0; j < n; ++j)
      if (j != i) others.push_back(dirs[j]), idx.push_back(j);
    Eigen::MatrixXd g(n - 1, n - 1), an(n - 1, n - 1);
    Eigen::VectorXd gi(n - 1);
    for (int a = 0; a < n - 1; ++a) {
      gi(a) = gram(idx[a], i);
      for (int b = 0; b < n - 1; ++b) g(a, b) = gram(idx[a], idx[b]), an(a, b) = angles(idx[a], idx[b]);
    }
    const RbfModel m(others, fit_with(others, an, g).best, &an);
    const Eigen::VectorXd w = m.weights_at(dirs[i]);
    // ||I_i - sum_j w_j I_j||^2 = G_ii - 2 w.g_i + w^T G w
    e(i) = std::max(0.0, gram(i, i) - 2 * w.dot(gi) + w.dot(g * w));
  }
  return e;
}

RbfModel read_rbf(const std::string& path, const Triangulation& t) {
  const json doc = read_manifest(path, "scheme");
  std::vector<int> ids = doc["ids"].get<std::vector<int>>();
  if (ids != t.ids)
    throw Error(path, "ids",
                "is the fit of another field (" + std::to_string(ids.size()) + " directions; this one has " +
                    std::to_string(t.ids.size()) + " or other ids): run scheme-fit on this field");
  return with_file(path, [&] {
    return RbfModel(t.dirs, {doc["width_rad"].get<double>(), doc["ridge"].get<double>(), doc["degree"].get<int>()});
  });
}

json rbf_record(const std::string& path, const RbfModel& m) {
  return {
      {"file", path}, {"width_rad", m.params().width_rad}, {"ridge", m.params().ridge}, {"degree", m.params().degree}};
}

LightWeights rbf_weights_for_map(const RbfModel& m, const Image& map, const MapLight& how) {
  check_map_shape(map, how);
  const int n = m.size();
  // per row: sum of L dw [phi(d); p(d)] ((n + q) x 3) and the totals; added in row order, so the result does not
  // depend on the number of threads
  const int q = m.terms();
  std::vector<Eigen::MatrixXd> rows(map.height, Eigen::MatrixXd::Zero(n + q, 3));
  std::vector<LightWeights> row_totals(map.height);
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < map.height; ++y) {
    Eigen::VectorXd f(n + q);
    LightWeights& t = row_totals[y];
    std::vector<TexelLight> row;
    texel_lights_in_row(map, how, y, row);
    for (const TexelLight& tl : row) {
      Eigen::RowVector3d l;
      for (int c = 0; c < 3; ++c) l(c) = how.scale * tl.px[c] * tl.solid_angle;
      if (tl.dir.z() < 0) {
        for (int c = 0; c < 3; ++c) t.dropped[c] += l(c);
        continue;
      }
      t.solid_angle_upper += tl.solid_angle;
      if (l.isZero(0)) continue;
      for (int i = 0; i < n; ++i) f(i) = m.phi(m.dirs()[i], tl.dir);
      m.poly(tl.dir, f.data() + n);
      rows[y] += f * l;
      for (int c = 0; c < 3; ++c) t.upper[c] += l(c);
      ++t.texels;
    }
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + q, 3);
  LightWeights lw;
  for (int y = 0; y < map.height; ++y) {
    rhs += rows[y];
    for (int c = 0; c < 3; ++c) lw.upper[c] += row_totals[y].upper[c], lw.dropped[c] += row_totals[y].dropped[c];
    lw.solid_angle_upper += row_totals[y].solid_angle_upper;
    lw.texels += row_totals[y].texels;
  }
  lw.k.assign(n, Rgb{{0, 0, 0}});
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXd k = m.weights_of(rhs.col(c));
    for (int i = 0; i < n; ++i) lw.k[i][c] = k(i);
  }
  return lw;
}

LightWeights rbf_weights_for_lights(const RbfModel& m, const std::vector<DirectionalLight>& lights) {
  const int n = m.size();
  LightWeights lw;
  lw.k.assign(n, Rgb{{0, 0, 0}});
  for (const auto& light : lights) {
    if (light.dir.z() < 0) {
      for (int c = 0; c < 3; ++c) lw.dropped[c] += light.rgb[c];
      continue;
    }
    const Eigen::VectorXd w = m.weights_at(light.dir);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) lw.k[i][c] += w(i) * light.rgb[c];
    for (int c = 0; c < 3; ++c) lw.upper[c] += light.rgb[c];
    ++lw.texels;
  }
  return lw;
}

json lambda_document(const Locator& loc, Scheme scheme, const RbfModel* rbf, const std::vector<Vec3>& dirs,
                     const std::vector<int>& ids) {
  const Triangulation& t = loc.triangulation();
  json qs = json::array();
  for (size_t i = 0; i < dirs.size(); ++i) {
    if (rbf) {  // every direction of the field weighs in
      const Eigen::VectorXd w = rbf->weights_at(dirs[i]);
      json q{{"theta_rad", theta_of(dirs[i])},
             {"phi_rad", phi_of(dirs[i])},
             {"in", "rbf"},
             {"ids", t.ids},
             {"lambda", std::vector<double>(w.data(), w.data() + w.size())}};
      if (!ids.empty()) q["id"] = ids[i];
      qs.push_back(q);
      continue;
    }
    const Lambda l = lambda_at(loc, dirs[i], scheme);
    json q{
        {"theta_rad", theta_of(dirs[i])}, {"phi_rad", phi_of(dirs[i])}, {"in", l.triangle >= 0 ? "triangle" : "arc"}};
    if (!ids.empty()) q["id"] = ids[i];
    json vid = json::array(), w = json::array();
    for (int c = 0; c < 3; ++c)
      if (l.v[c] >= 0) vid.push_back(t.ids[l.v[c]]), w.push_back(l.w[c]);
    q["ids"] = vid, q["lambda"] = w;
    qs.push_back(q);
  }
  return {{"schema", schema_id("lambda")}, {"queries", qs}};
}

}  // namespace rf
