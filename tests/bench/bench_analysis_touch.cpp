// What reading the field's images costs the analysis before any arithmetic: COUNT analysis-cache entries (ids FIRST
// on, as refine-next maps them from CACHE), then the inner products of consecutive entries, twice. The first pass
// touches every page of every entry for the first time in this process; the second pass does the same arithmetic on
// pages already touched, so the difference is what the machine charges for a page first touched (on this project's
// virtual machines about 1.4 us per 4 KiB page). Then entries 2.. streamed (read a block at a time into one buffer, as
// refine-next reads every image but the few it holds), each against the first, already mapped.
//   bench-analysis-touch DIR FIRST_ID COUNT CACHE   prints CPU seconds: mapping, first pass, second pass, streamed
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "field/analysis_cache.hpp"

namespace {
double cpu_since(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) return 2;
  const std::string dir = argv[1], cache = argv[4];
  const int first = std::atoi(argv[2]), count = std::atoi(argv[3]);
  const rf::Image like = rf::read_exr_header(rf::image_path(dir, first));
  std::clock_t c0 = std::clock();
  std::vector<rf::AnalysisImage> images;
  int hits = 0;
  for (int j = 0; j < count; ++j) {
    bool hit = false;
    images.push_back(rf::read_analysis_image(rf::image_path(dir, first + j), &like, {}, 1, cache, &hit));
    hits += hit;
  }
  const double map = cpu_since(c0);
  if (hits != count) {
    std::fprintf(stderr, "bench-analysis-touch: %d of %d entries missing\n", count - hits, count);
    return 1;
  }
  double pass[2], sum = 0;
  for (double& p : pass) {
    c0 = std::clock();
    for (int j = 0; j + 1 < count; ++j) sum += rf::inner_product(images[j], images[j + 1]);
    p = cpu_since(c0);
  }
  c0 = std::clock();
  for (int j = 1; j < count; ++j) {
    double v = 0;
    if (!rf::stream_inner_products(rf::image_path(dir, first + j), &like, {}, 1, cache, {&images[0]}, &v)) return 1;
    sum += v;
  }
  const double streamed = cpu_since(c0);
  std::printf("%.6f %.6f %.6f %.6f\n", map, pass[0], pass[1], streamed);
  return sum == sum ? 0 : 1;  // the sums used, so that no pass is optimised away
}
