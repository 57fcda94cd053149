#include "refine/two_level.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace rf {

std::vector<int> select_wide(const Triangulation& tri, const DirectionSet& set, double threshold_rad) {
  std::vector<int> out;
  for (size_t i = 0; i < tri.ids.size(); ++i) {
    if (set.inserted[i] != 0) continue;
    double nearest = M_PI;
    for (int k : tri.one_rings[i]) nearest = std::min(nearest, angle_between(tri.dirs[i], tri.dirs[k]));
    if (nearest > threshold_rad) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<int> kernel_by_density(const Triangulation& tri, const std::vector<KernelStep>& ladder) {
  std::vector<int> out(tri.ids.size(), 0);
  for (size_t i = 0; i < tri.ids.size(); ++i) {
    double spacing = 0;
    for (int k : tri.one_rings[i]) spacing = std::max(spacing, angle_between(tri.dirs[i], tri.dirs[k]));
    int s = 0;
    while (s + 1 < static_cast<int>(ladder.size()) && spacing > ladder[s].limit_rad) ++s;
    out[i] = s;
  }
  return out;
}

std::vector<KernelStep> parse_kernel_ladder(const std::string& text) {
  std::vector<KernelStep> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t colon = item.find(':');
    KernelStep k{item.substr(0, colon), M_PI};
    if (k.kernel.empty()) throw Error("", "kernels", "an empty kernel name in \"" + text + "\"");
    if (colon != std::string::npos) {
      char* end = nullptr;
      const std::string num = item.substr(colon + 1);
      const double deg = std::strtod(num.c_str(), &end);
      if (num.empty() || *end != '\0' || !(deg > 0))
        throw Error("", "kernels", "\"" + item + "\" needs a positive limit in degrees");
      k.limit_rad = deg * M_PI / 180;
      if (!out.empty() && !(k.limit_rad > out.back().limit_rad))
        throw Error("", "kernels", "limits must grow from narrow to wide");
    } else if (comma != std::string::npos) {
      throw Error("", "kernels", "\"" + item + "\" needs a limit (only the widest kernel has none)");
    }
    out.push_back(k);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < 2) throw Error("", "kernels", "name at least two kernels, narrow to wide");
  return out;
}

std::array<double, 3> pixel_sums(const Image& img) {
  std::array<double, 3> s{0, 0, 0};
  for (size_t p = 0; p < img.rgb.size(); ++p) s[p % 3] += img.rgb[p];
  return s;
}

namespace {
std::array<double, 3> scale_from_sums(const Triangulation& tri, int i, const std::vector<std::array<double, 3>>& narrow,
                                      const std::array<double, 3>& w) {
  std::array<double, 3> mean = narrow[i];
  for (int k : tri.one_rings[i])
    for (int c = 0; c < 3; ++c) mean[c] += narrow[k][c];
  const double count = 1.0 + tri.one_rings[i].size();
  std::array<double, 3> s;
  for (int c = 0; c < 3; ++c) s[c] = w[c] > 0 ? mean[c] / count / w[c] : 1.0;
  return s;
}
}  // namespace

WideScale parse_wide_scale(const std::string& name) {
  if (name == "local") return WideScale::local;
  if (name == "global") return WideScale::global;
  if (name == "none") return WideScale::none;
  throw Error("", "scale", "is \"" + name + "\"; expected local, global or none");
}

std::vector<std::array<double, 3>> two_level_scales(const Triangulation& tri,
                                                    const std::vector<std::array<double, 3>>& narrow_sums,
                                                    const std::vector<std::array<double, 3>>& wide_sums,
                                                    const std::vector<char>& is_wide, WideScale mode) {
  const size_t n = is_wide.size();
  std::vector<std::array<double, 3>> local(n, {1, 1, 1});
  std::array<double, 3> num{0, 0, 0}, den{0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    if (!is_wide[i]) continue;
    local[i] = scale_from_sums(tri, static_cast<int>(i), narrow_sums, wide_sums[i]);
    for (int c = 0; c < 3; ++c) num[c] += local[i][c] * wide_sums[i][c], den[c] += wide_sums[i][c];
  }
  if (mode == WideScale::local) return local;
  std::array<double, 3> one{1, 1, 1};
  if (mode == WideScale::global)
    for (int c = 0; c < 3; ++c) one[c] = den[c] > 0 ? num[c] / den[c] : 1;
  std::vector<std::array<double, 3>> s(n, {1, 1, 1});
  for (size_t i = 0; i < n; ++i)
    if (is_wide[i]) s[i] = one;
  return s;
}

}  // namespace rf
