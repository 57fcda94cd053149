// make bench: triangulate, weights and fixed-pattern, time beside quality, each case in its own process so its
// peak memory is its own. Anchors measured in the same run: bare Qhull on the same points for triangulate.
#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertexSet.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "image/exr.hpp"
#include "light/target.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/fixed_pattern.hpp"

using namespace rf;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double peak_mb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// Median wall time of fn over reps runs.
double median_s(int reps, const std::function<void()>& fn) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const double t0 = now();
    fn();
    t.push_back(now() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void in_child(const std::function<void()>& fn) {
  std::fflush(stdout);
  pid_t pid = fork();
  if (pid == 0) {
    fn();
    std::fflush(stdout);
    _exit(0);
  }
  int st;
  waitpid(pid, &st, 0);
}

std::vector<int> iota_ids(size_t n) {
  std::vector<int> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = static_cast<int>(i);
  return ids;
}

void bench_triangulate(int n) {
  const auto dirs = spiral_hemisphere(n);
  const auto ids = iota_ids(n);
  std::vector<double> coords;
  for (const auto& d : dirs) coords.insert(coords.end(), {d.x(), d.y(), d.z()});
  coords.insert(coords.end(), {0, 0, -1});
  const int reps = n >= 100000 ? 3 : 7;
  long facets = 0;
  const double t_qhull = median_s(reps, [&] {
    orgQhull::Qhull qh;
    qh.runQhull("", 3, n + 1, coords.data(), "Qt");
    facets = 0;
    for (const auto& f : qh.facetList()) facets += f.vertices().count() == 3;
  });
  Triangulation t;
  const double t_ours = median_s(reps, [&] { t = triangulate(ids, dirs); });
  // quality: the triangles' solid angles against the region their boundary encloses (independent sum)
  const double covered = covered_solid_angle(t);
  std::printf("triangulate   %8d dirs  %9.1f ms  qhull %8.1f ms  ratio %5.2f  %7.1f MB  %d triangles, covers %.6f sr\n",
              n, 1e3 * t_ours, 1e3 * t_qhull, t_ours / t_qhull, peak_mb(), static_cast<int>(t.tris.size()), covered);
}

void bench_weights(int n, const Image& map, const char* map_name) {
  const auto dirs = spiral_hemisphere(n);
  const Triangulation t = triangulate(iota_ids(n), dirs);
  LightWeights w;
  const double secs = median_s(5, [&] {
    const Locator loc(t);
    w = weights_for_map(loc, Scheme::solid_angle, map, MapLight{});
  });
  double err = 0;
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (const auto& k : w.k) sum += k[c];
    err = std::max(err, std::abs(sum - w.upper[c]) / w.upper[c]);
  }
  const double texels = static_cast<double>(map.width) * map.height;
  std::printf(
      "weights       %8d dirs  %9.1f ms  %s %dx%d  %5.1f ns/texel  %7.1f MB  |sum k - integral|/integral %.1e\n", n,
      1e3 * secs, map_name, map.width, map.height, 1e9 * secs / texels, peak_mb(), err);
}

void bench_pattern(int n) {
  PatternOptions o;
  o.count = n;
  Pattern p;
  const double secs = median_s(1, [&] { p = fixed_pattern(o); });
  // Quality: energy of the 2N mirrored charges against the asymptotic Thomson energy of 2N free charges,
  // E(M) ~ M^2/2 - 0.5523 M^1.5 (the mirror constraint costs a little above it), and the separation spread.
  const double M = p.charges;
  const double e_asym = M * M / 2 - 0.5523 * std::pow(M, 1.5);
  std::printf(
      "fixed-pattern %8d dirs  %9.1f ms  %5d iterations  %7.1f MB  energy %.6g (%.2e above asymptotic), "
      "min/mean nn %.3f/%.3f deg\n",
      n, 1e3 * secs, p.iterations, peak_mb(), p.energy, (p.energy - e_asym) / e_asym, p.min_nn_rad * 180 / M_PI,
      p.mean_nn_rad * 180 / M_PI);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string map_path = argc > 1 ? argv[1] : "tests/data/envmaps/studio.exr";
  const bool quick = argc > 2 && std::string(argv[2]) == "quick";
  std::printf("# geometry benchmarks, %d threads; times are medians; MB is the peak RSS of the case's process\n",
              static_cast<int>(std::thread::hardware_concurrency()));
  for (int n : {1000, 10000, 100000}) in_child([&] { bench_triangulate(n); });
  in_child([&] {
    const Image small = read_exr(map_path);
    Image big;  // 4096x2048 by repeating each texel 4x4: the same light at 16x the texels
    big.width = small.width * 4, big.height = small.height * 4;
    big.rgb.resize(static_cast<size_t>(big.width) * big.height * 3);
    for (int y = 0; y < big.height; ++y)
      for (int x = 0; x < big.width; ++x)
        for (int c = 0; c < 3; ++c) big.at(x, y)[c] = small.at(x / 4, y / 4)[c];
    for (int n : {256, 1025, 10000}) {
      bench_weights(n, small, "studio");
      bench_weights(n, big, "studio");
    }
  });
  for (int n : {256, 1025}) in_child([&] { bench_pattern(n); });
  if (!quick) in_child([&] { bench_pattern(10000); });
  return 0;
}
