#include "light/kernel.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/manifest.hpp"

namespace rf {

double Kernel::eval(double d) const {
  if (d <= radius_rad.front()) return intensity.front();
  for (size_t k = 1; k < radius_rad.size(); ++k)
    if (d <= radius_rad[k]) {
      const double f = (d - radius_rad[k - 1]) / (radius_rad[k] - radius_rad[k - 1]);
      return intensity[k - 1] + f * (intensity[k] - intensity[k - 1]);
    }
  return 0;
}

double Kernel::power() const {
  const int steps = 4000;
  const double h = support_rad() / steps;
  double s = 0;
  for (int i = 0; i < steps; ++i) {
    const double d = (i + 0.5) * h;
    s += eval(d) * std::sin(d) * h;
  }
  return 2 * M_PI * s;
}

Kernel builtin_kernel(const std::string& name) {
  const double deg = M_PI / 180;
  Kernel k;
  k.name = name;
  if (name == "narrow") {
    k.radius_rad = {0, 3.0 * deg, 3.75 * deg, 4.5 * deg};
    k.intensity = {1, 1, 0.35, 0};
  } else if (name == "wide") {
    for (int i = 0; i <= 18; ++i) {
      const double d = 9.0 * deg * i / 18;
      k.radius_rad.push_back(d);
      k.intensity.push_back(0.5 * (1 + std::cos(M_PI * i / 18)));
    }
  } else {
    throw Error("", "kernel", "is \"" + name + "\"; expected narrow or wide");
  }
  return k;
}

Kernel load_kernel(const std::string& spec) {
  if (spec.size() < 5 || spec.compare(spec.size() - 5, 5, ".json") != 0) return builtin_kernel(spec);
  const json doc = read_manifest(spec, "kernel");
  Kernel k;
  k.name = doc["name"].get<std::string>();
  for (size_t i = 0; i < doc["profile"].size(); ++i) {
    const double a = doc["profile"][i][0].get<double>() * M_PI / 180, v = doc["profile"][i][1].get<double>();
    const std::string f = "profile[" + std::to_string(i) + "]";
    if (i == 0 && a != 0) throw Error(spec, f, "the profile must start at 0 degrees");
    if (i > 0 && !(a > k.radius_rad.back())) throw Error(spec, f, "angles must increase");
    if (a > M_PI / 2) throw Error(spec, f, "a kernel wider than 90 degrees is not a spotlight");
    k.radius_rad.push_back(a), k.intensity.push_back(v);
  }
  if (k.intensity.front() <= 0) throw Error(spec, "profile[0]", "the centre must be lit");
  return k;
}

std::vector<KernelSample> sample_kernel(const Kernel& k, const Vec3& c, int rings) {
  const Vec3 helper = std::abs(c.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
  const Vec3 e1 = helper.cross(c).normalized(), e2 = c.cross(e1);
  const double step = k.support_rad() / rings;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  std::vector<KernelSample> out;
  double total = 0;
  for (int j = 0; j < rings; ++j) {
    const double d0 = j * step, d1 = (j + 1) * step, d = 0.5 * (d0 + d1);
    const int m = j == 0 ? 1 : static_cast<int>(std::ceil(2 * M_PI * (j + 0.5)));
    const double ring_sr = 2 * M_PI * (std::cos(d0) - std::cos(d1));
    const double w = k.eval(d) * ring_sr / m;
    if (w <= 0) continue;
    for (int s = 0; s < m; ++s) {
      const double a = 2 * M_PI * s / m + golden * j;
      const double dd = j == 0 ? 0.0 : d;
      out.push_back({(std::cos(dd) * c + std::sin(dd) * (std::cos(a) * e1 + std::sin(a) * e2)).normalized(), w});
      total += w;
    }
  }
  for (auto& s : out) s.weight /= total;
  return out;
}

}  // namespace rf
