// The image types every format reads into and writes from: linear float RGB (Image) and 8-bit codes (Image8).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rf {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width*height*3, row-major, top row first, interleaved R,G,B
  // String attributes stored in the EXR header under "rf:<key>": what the image shows (direction, kernel, scene).
  std::map<std::string, std::string> attrs;
  const float* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  float* at(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width*height*3, top row first
};

}  // namespace rf
