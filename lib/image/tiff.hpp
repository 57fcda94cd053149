// 16-bit linear TIFF frames (libtiff): RGB (or grey), 16 bits per sample, values 0-65535 for 0-1.
#pragma once
#include <string>

#include "image/exr.hpp"

namespace rf {

Image read_tiff16_linear(const std::string& path);
void write_tiff16_linear(const std::string& path, const Image& img);  // clamped to [0, 1]; atomic

}  // namespace rf
