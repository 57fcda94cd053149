// Test helper: how far two 8-bit PNGs differ, as JSON: {"max": code, "mean": code, "over": pixels above T}.
//   png-diff A.png B.png [T] [X Y]   (B compared against A's pixels at offset X,Y: a crop of a screenshot)
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "image/png.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: png-diff A.png B.png [THRESHOLD] [X Y]\n");
    return 2;
  }
  try {
    const rf::Image8 a = rf::read_png(argv[1]), b = rf::read_png(argv[2]);
    const int t = argc >= 4 ? std::atoi(argv[3]) : 0;
    const int ox = argc == 6 ? std::atoi(argv[4]) : 0, oy = argc == 6 ? std::atoi(argv[5]) : 0;
    if (ox + b.width > a.width || oy + b.height > a.height) {
      std::fprintf(stderr, "png-diff: %s (%dx%d) does not hold %s (%dx%d) at %d,%d\n", argv[1], a.width, a.height,
                   argv[2], b.width, b.height, ox, oy);
      return 1;
    }
    int worst = 0, over = 0;
    double sum = 0;
    for (int y = 0; y < b.height; ++y)
      for (int x = 0; x < b.width; ++x) {
        int px = 0;
        for (int c = 0; c < 3; ++c)
          px = std::max(px, std::abs(a.rgb[((size_t)(y + oy) * a.width + x + ox) * 3 + c] -
                                     b.rgb[((size_t)y * b.width + x) * 3 + c]));
        worst = std::max(worst, px), sum += px, over += px > t;
      }
    std::printf("{\"max\": %d, \"mean\": %.4f, \"over\": %d, \"pixels\": %d}\n", worst, sum / (b.width * b.height),
                over, b.width * b.height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "png-diff: %s\n", e.what());
    return 1;
  }
  return 0;
}
