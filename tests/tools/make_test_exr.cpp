// Test helper: writes small OpenEXR files with chosen content, including what the tools must reject.
//   make-test-exr OUT W H const R G B | nan | inf | ramp | columns X0 X1 (1 in columns X0 <= x < X1, black elsewhere)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "image/exr.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: make-test-exr OUT W H const R G B | nan | inf | ramp | columns X0 X1\n");
    return 2;
  }
  rf::Image img;
  img.width = std::atoi(argv[2]), img.height = std::atoi(argv[3]);
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 1.f);
  const std::string mode = argv[4];
  if (mode == "const" && argc == 8)
    for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<float>(std::atof(argv[5 + i % 3]));
  else if (mode == "nan")
    img.at(img.width / 2, img.height / 3)[0] = std::numeric_limits<float>::quiet_NaN();
  else if (mode == "inf")
    img.at(1, 1)[2] = std::numeric_limits<float>::infinity();
  else if (mode == "columns" && argc == 7)
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y)[c] = x >= std::atoi(argv[5]) && x < std::atoi(argv[6]) ? 1.f : 0.f;
  else if (mode == "ramp")
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) img.at(x, y)[0] = static_cast<float>(x + y * img.width);
  rf::write_exr(argv[1], img, rf::PixelFormat::float32);
  return 0;
}
