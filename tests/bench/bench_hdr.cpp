// make bench-hdr, the C++ side: hdr-merge's calibration and merge on a bracket, compute only (the frames already
// decoded, as OpenCV's timings are), median of 5 runs.
//   bench-hdr BRACKET.json   -> "calibrate_s merge_s iterations"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "hdr/bracket.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench-hdr BRACKET.json\n");
    return 2;
  }
  const rf::Bracket b = rf::read_bracket(argv[1]);
  std::vector<rf::Image8> codes;
  for (const auto& f : b.frames) codes.push_back(rf::read_frame(f.file));
  std::vector<rf::Frame> frames;
  for (size_t i = 0; i < codes.size(); ++i) frames.push_back({&codes[i], b.frames[i].exposure_s});
  auto median_s = [](auto&& fn) {
    std::vector<double> t;
    for (int k = 0; k < 5; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      fn();
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[2];
  };
  rf::Calibration cal;
  const double tc = median_s([&] { cal = rf::calibrate_robertson({frames}); });
  const double tm = median_s([&] { rf::merge_robertson(frames, cal.response, nullptr); });
  std::printf("%.4f %.4f %d\n", tc, tm, cal.iterations);
  return 0;
}
