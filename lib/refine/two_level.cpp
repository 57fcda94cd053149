#include "refine/two_level.hpp"

#include <algorithm>

namespace rf {

std::vector<int> select_wide(const Triangulation& tri, const DirectionSet& set, WideRule rule, double threshold_rad) {
  std::vector<int> out;
  for (size_t i = 0; i < tri.ids.size(); ++i) {
    if (rule == WideRule::paper && set.inserted[i] != 0) continue;
    double nearest = M_PI;
    for (int k : tri.one_rings[i]) nearest = std::min(nearest, angle_between(tri.dirs[i], tri.dirs[k]));
    if (nearest > threshold_rad) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::array<double, 3> pixel_sums(const Image& img) {
  std::array<double, 3> s{0, 0, 0};
  for (size_t p = 0; p < img.rgb.size(); ++p) s[p % 3] += img.rgb[p];
  return s;
}

std::array<double, 3> wide_scale(const Triangulation& tri, int i, const std::vector<std::array<double, 3>>& narrow,
                                 const Image& wide) {
  std::array<double, 3> mean = narrow[i];
  for (int k : tri.one_rings[i])
    for (int c = 0; c < 3; ++c) mean[c] += narrow[k][c];
  const double count = 1.0 + tri.one_rings[i].size();
  const std::array<double, 3> w = pixel_sums(wide);
  std::array<double, 3> s;
  for (int c = 0; c < 3; ++c) s[c] = w[c] > 0 ? mean[c] / count / w[c] : 1.0;
  return s;
}

}  // namespace rf
