#include "light/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "core/error.hpp"

namespace rf {

Spectrum spectrum_of(const std::vector<double>& profile) {
  if (profile.size() < 4) throw Error("", "profile", "needs at least 4 samples");
  Spectrum s;
  s.profile = profile;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> f;
  fft.fwd(f, profile);
  const double p0 = std::norm(f[0]);
  if (!(p0 > 0)) throw Error("", "profile", "carries no light (its mean is not positive)");
  const size_t half = profile.size() / 2;
  s.power.resize(half + 1);
  for (size_t v = 0; v <= half; ++v) s.power[v] = std::norm(f[v]) / p0;
  auto first_below = [&](double level) {
    for (size_t v = 1; v <= half; ++v)
      if (s.power[v] < level) return static_cast<int>(v);
    return 0;
  };
  s.v10 = first_below(0.1), s.v50 = first_below(0.5);
  s.d10_deg = s.v10 ? 360.0 / (2 * s.v10) : 0;
  s.d50_deg = s.v50 ? 360.0 / (2 * s.v50) : 0;
  return s;
}

std::vector<double> kernel_profile(const Kernel& k, double theta_rad, int samples) {
  const Vec3 centre = dir_from_theta_phi(theta_rad, 0);
  std::vector<double> p(samples);
  for (int i = 0; i < samples; ++i) {
    const Vec3 d = dir_from_theta_phi(theta_rad, 2 * M_PI * i / samples);
    p[i] = k.eval(std::acos(std::clamp(d.dot(centre), -1.0, 1.0)));
  }
  return p;
}

MapProfile map_profile(const Image& map, const MapLight& how, int samples, double threshold) {
  const auto lum = [&](int x, int y) {
    const float* px = map.at(x, y);
    return 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2];
  };
  double peak = 0;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) peak = std::max(peak, lum(x, y));
  if (!(peak > 0)) throw Error("", "", "the image is black: no light to measure");
  Vec3 sum = Vec3::Zero();
  TexelPart parts[2];
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const double l = lum(x, y);
      if (l <= threshold * peak) continue;
      const int n = texel_parts(map, how, x, y, parts);
      for (int k = 0; k < n; ++k) sum += l * parts[k].solid_angle * parts[k].dir;
    }
  MapProfile out;
  const Vec3 c = sum.normalized();
  out.theta_rad = theta_of(c), out.phi_rad = phi_of(c);
  const double bin = 2 * M_PI / samples;
  std::vector<double> acc(samples, 0);
  std::vector<int> count(samples, 0);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int n = texel_parts(map, how, x, y, parts);
      for (int k = 0; k < n; ++k) {
        // on the circle: within half a bin, or half a texel where texels are larger than bins
        // (a texel's extent in theta: about sqrt(solid angle / sin theta))
        const double band =
            std::max(bin / 2, 0.5 * std::sqrt(parts[k].solid_angle / std::max(1e-3, std::sin(theta_of(parts[k].dir)))));
        if (std::abs(theta_of(parts[k].dir) - out.theta_rad) > band) continue;
        double dphi = std::remainder(phi_of(parts[k].dir) - out.phi_rad, 2 * M_PI);
        if (dphi < 0) dphi += 2 * M_PI;
        const int b = static_cast<int>(std::lround(dphi / bin)) % samples;
        acc[b] += lum(x, y), ++count[b];
      }
    }
  out.profile.assign(samples, 0);
  std::vector<int> filled;
  for (int b = 0; b < samples; ++b)
    if (count[b]) out.profile[b] = acc[b] / count[b], filled.push_back(b);
  if (filled.empty())
    throw Error("", "",
                "no texel lies on the circle of constant theta through the light's centre (theta " +
                    std::to_string(out.theta_rad * 180 / M_PI) + " degrees)");
  out.empty_bins = samples - static_cast<int>(filled.size());
  for (size_t i = 0; i < filled.size(); ++i) {  // linear between consecutive filled bins, around the circle
    const int a = filled[i], b = filled[(i + 1) % filled.size()];
    const int gap = (b - a + samples) % samples;
    for (int j = 1; j < gap; ++j)
      out.profile[(a + j) % samples] = out.profile[a] + (out.profile[b] - out.profile[a]) * j / gap;
  }
  return out;
}

}  // namespace rf
