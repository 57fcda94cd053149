#include "calib/calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "core/error.hpp"
#include "light/target.hpp"

namespace rf {

CalSample measure_photo(const Image& img, double threshold, double radius_px) {
  MapLight how;
  how.projection = Projection::fisheye;
  how.lens.radius = radius_px;
  double peak = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3)
    peak = std::max(peak, double(img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2]));
  CalSample s;
  if (!(peak > 0)) return s;
  Vec3 sum = Vec3::Zero();
  TexelPart parts[2];
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.at(x, y);
      const double l = (p[0] + p[1] + p[2]) / 3.0;
      if (3 * l <= threshold * peak) continue;
      if (texel_parts(img, how, x, y, parts) != 1) continue;
      sum += l * parts[0].solid_angle * parts[0].dir;
      s.brightness += l * parts[0].solid_angle;
      ++s.pixels;
    }
  if (s.pixels == 0) return s;
  s.lit = true;
  s.dir = sum.normalized();
  return s;
}

json calibration_to_json(const RigCalibration& c) {
  json t = json::array();
  for (const auto& s : c.samples) {
    json e{{"head", s.head}, {"pan_deg", s.pan_deg}, {"tilt_deg", s.tilt_deg}, {"lit", s.lit}};
    if (s.lit)
      e["theta_rad"] = theta_of(s.dir), e["phi_rad"] = phi_of(s.dir), e["brightness"] = s.brightness,
      e["pixels"] = s.pixels;
    t.push_back(e);
  }
  return {{"schema", "rf/calibration/1"}, {"heads", c.heads}, {"step_deg", c.step_deg}, {"table", t}};
}

RigCalibration read_calibration(const std::string& path) {
  const json doc = read_manifest(path, "calibration");
  RigCalibration c;
  c.heads = doc["heads"].get<std::vector<std::string>>();
  c.step_deg = doc["step_deg"];
  for (const auto& e : doc["table"]) {
    CalSample s;
    s.head = e["head"], s.pan_deg = e["pan_deg"], s.tilt_deg = e["tilt_deg"], s.lit = e["lit"];
    if (s.head < 0 || s.head >= static_cast<int>(c.heads.size()))
      throw Error(path, "table",
                  "names head " + std::to_string(s.head) + ", but there are " + std::to_string(c.heads.size()));
    if (s.lit)
      s.dir = dir_from_theta_phi(e["theta_rad"], e["phi_rad"]), s.brightness = e["brightness"], s.pixels = e["pixels"];
    c.samples.push_back(s);
  }
  return c;
}

namespace {

// One head's table as a grid of pan x tilt (pan wraps when the table covers whole turns).
class Grid {
 public:
  Grid(const RigCalibration& c, int head) : step_(c.step_deg) {
    // the grid's origin: the smallest pan and tilt of the table (indices count steps from there)
    bool first = true;
    for (const auto& s : c.samples)
      if (s.head == head) {
        pan0_ = first ? s.pan_deg : std::min(pan0_, s.pan_deg),
        tilt0_ = first ? s.tilt_deg : std::min(tilt0_, s.tilt_deg);
        first = false;
      }
    for (const auto& s : c.samples)
      if (s.head == head) cells_[key(index(s.pan_deg - pan0_), index(s.tilt_deg - tilt0_))] = &s;
    int max_pan = 0;
    for (const auto& [k, s] : cells_) max_pan = std::max(max_pan, static_cast<int>(k >> 20));
    const double turn = 360.0 / step_;
    wrap_ = std::abs(turn - std::round(turn)) < 1e-9 && max_pan + 1 >= std::round(turn)
                ? static_cast<int>(std::round(turn))
                : 0;
  }
  // Catmull-Rom in pan and tilt over the 4 x 4 samples around (pan, tilt); bilinear over the 2 x 2 where the 4 x 4
  // is not all lit; false where those are not either.
  bool eval(double pan, double tilt, Vec3* dir, double* brightness) const {
    const double x = (pan - pan0_) / step_, y = (tilt - tilt0_) / step_;
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    const double u = x - i, v = y - j;
    auto w = [](double t, double out[4]) {
      out[0] = 0.5 * (-t + 2 * t * t - t * t * t), out[1] = 0.5 * (2 - 5 * t * t + 3 * t * t * t);
      out[2] = 0.5 * (t + 4 * t * t - 3 * t * t * t), out[3] = 0.5 * (-t * t + t * t * t);
    };
    double wu[4], wv[4];
    w(u, wu), w(v, wv);
    Vec3 d = Vec3::Zero();
    double b = 0;
    bool full = true;
    for (int a = 0; a < 4 && full; ++a)
      for (int c = 0; c < 4 && full; ++c) {
        const CalSample* s = at(i - 1 + a, j - 1 + c);
        if (!s || !s->lit) {
          full = false;
          break;
        }
        d += wu[a] * wv[c] * s->dir, b += wu[a] * wv[c] * s->brightness;
      }
    if (!full) {  // at the edge of what the heads reach (the floor, the table's ends): bilinear on the 2 x 2
      d = Vec3::Zero(), b = 0;
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 2; ++c) {
          const CalSample* s = at(i + a, j + c);
          if (!s || !s->lit) return false;
          const double w = (a ? u : 1 - u) * (c ? v : 1 - v);
          d += w * s->dir, b += w * s->brightness;
        }
    }
    *dir = d.normalized(), *brightness = b;
    return true;
  }

 private:
  static int64_t key(int i, int j) { return (static_cast<int64_t>(i) << 20) + j; }
  int index(double deg) const { return static_cast<int>(std::lround(deg / step_)); }
  const CalSample* at(int i, int j) const {
    if (wrap_) i = ((i % wrap_) + wrap_) % wrap_;
    const auto it = cells_.find(key(i, j));
    return it == cells_.end() ? nullptr : it->second;
  }
  double step_, pan0_ = 0, tilt0_ = 0;
  int wrap_ = 0;
  std::map<int64_t, const CalSample*> cells_;
};

struct Solve {
  bool ok = false;
  double pan = 0, tilt = 0, brightness = 0;
};

// Gauss-Newton on the interpolated table from the nearest sample: the (pan, tilt) whose direction is d.
Solve solve_head(const RigCalibration& c, int head, const Vec3& d) {
  Solve out;
  const CalSample* n0 = nullptr;
  for (const auto& s : c.samples)
    if (s.head == head && s.lit && (!n0 || s.dir.dot(d) > n0->dir.dot(d))) n0 = &s;
  if (!n0 || std::acos(std::min(1.0, n0->dir.dot(d))) > c.step_deg * M_PI / 180) return out;
  const Grid g(c, head);
  double p = n0->pan_deg, t = n0->tilt_deg, b = 0;
  const double h = 0.05;
  for (int it = 0; it < 20; ++it) {
    Vec3 f, fp0, fp1, ft0, ft1;
    double bb;
    if (!g.eval(p, t, &f, &b) || !g.eval(p - h, t, &fp0, &bb) || !g.eval(p + h, t, &fp1, &bb) ||
        !g.eval(p, t - h, &ft0, &bb) || !g.eval(p, t + h, &ft1, &bb))
      return out;
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = (fp1 - fp0) / (2 * h), J.col(1) = (ft1 - ft0) / (2 * h);
    const Vec3 r = d - f;
    if (r.norm() < 1e-9) break;
    // near a beam straight up pan hardly moves the light: the step is ill-defined there
    const Eigen::Matrix2d JtJ = J.transpose() * J;
    if (JtJ.determinant() < 1e-12 * JtJ.trace() * JtJ.trace() + 1e-20) return out;
    const Eigen::Vector2d step = JtJ.ldlt().solve(J.transpose() * r);
    const double len = step.norm(), cap = c.step_deg;
    p += (len > cap ? cap / len : 1) * step(0), t += (len > cap ? cap / len : 1) * step(1);
  }
  Vec3 f;
  if (!g.eval(p, t, &f, &b) || std::acos(std::min(1.0, f.dot(d))) > 1e-4) return out;
  out.ok = true, out.pan = std::fmod(p + 720.0, 360.0), out.tilt = t, out.brightness = b;
  if (out.pan > p + 1e-9 || out.pan < p - 1e-9) {
    // keep the pan inside the table when it covers the value (a table of 0-430 reaches both p and p - 360)
    if (p >= 0) out.pan = p;
  }
  return out;
}

}  // namespace

Aim aim_with(const RigCalibration& c, const Vec3& d, int head) {
  const Solve s = solve_head(c, head, d);
  Aim a;
  if (s.ok) a = {head, s.pan, s.tilt, s.brightness};
  return a;
}

Aim aim_for(const RigCalibration& c, const Vec3& d) {
  Aim best;
  for (int h = 0; h < static_cast<int>(c.heads.size()); ++h) {
    const Solve s = solve_head(c, h, d);
    if (s.ok && (best.head < 0 || s.brightness > best.brightness)) best = {h, s.pan, s.tilt, s.brightness};
  }
  return best;
}

}  // namespace rf
