// What a capture step pays to store its new images for the analysis (field/analysis_cache.hpp): each image read
// first (not timed), then stored from memory into CACHE as the capture step does after writing it.
//   bench-analysis-store DIR FIRST_ID COUNT BOX CACHE   prints: wall seconds, CPU seconds
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "field/analysis_cache.hpp"

int main(int argc, char** argv) {
  if (argc != 6) return 2;
  const std::string dir = argv[1], cache = argv[5];
  const int first = std::atoi(argv[2]), count = std::atoi(argv[3]), box = std::atoi(argv[4]);
  std::vector<std::string> paths;
  std::vector<rf::Image> images;
  for (int j = 0; j < count; ++j) {
    paths.push_back(rf::image_path(dir, first + j));
    images.push_back(rf::read_field_image(paths.back()));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int j = 0; j < count; ++j)
    rf::store_analysis_image(paths[j], images[j], rf::PixelFormat::float32, {}, box, cache);
  const double c = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("%.6f %.6f\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), c);
  return 0;
}
