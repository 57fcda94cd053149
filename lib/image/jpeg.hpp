// 8-bit JPEG input (libjpeg-turbo), decoded to linear float RGB through the sRGB transfer curve.
#pragma once
#include <string>

#include "image/exr.hpp"

namespace rf {

Image read_jpeg_linear(const std::string& path);
float srgb_to_linear(float v);  // v in [0, 1]

}  // namespace rf
