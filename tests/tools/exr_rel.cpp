// Test helper: per-pixel relative error of image A against reference B, after one scale (the median of A / B),
// over the channels where MIN < B < MAX, as JSON: {"n", "scale", "mean", "p90", "worst"}.
//   exr-rel A.exr B.exr MIN MAX
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "image/exr.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: exr-rel A.exr B.exr MIN MAX\n");
    return 2;
  }
  try {
    const rf::Image a = rf::read_exr(argv[1]), b = rf::read_exr(argv[2]);
    if (a.rgb.size() != b.rgb.size()) throw std::runtime_error("the images differ in size");
    const double lo = std::atof(argv[3]), hi = std::atof(argv[4]);
    std::vector<double> r;
    for (size_t i = 0; i < a.rgb.size(); ++i)
      if (b.rgb[i] > lo && b.rgb[i] < hi) r.push_back(a.rgb[i] / b.rgb[i]);
    if (r.empty()) throw std::runtime_error("no pixel in range");
    std::vector<double> s = r;
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    const double scale = s[s.size() / 2];
    std::vector<double> e;
    double mean = 0;
    for (double q : r) e.push_back(std::abs(q / scale - 1)), mean += e.back() / r.size();
    std::sort(e.begin(), e.end());
    std::printf("{\"n\": %zu, \"scale\": %.9g, \"mean\": %.6g, \"p90\": %.6g, \"worst\": %.6g}\n", r.size(), scale,
                mean, e[e.size() * 9 / 10], e.back());
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "exr-rel: %s\n", ex.what());
    return 1;
  }
  return 0;
}
