// 8-bit JPEG input (libjpeg-turbo), decoded to linear float RGB through the sRGB transfer curve.
#pragma once
#include <string>

#include "image/exr.hpp"
#include "image/png.hpp"

namespace rf {

Image8 read_jpeg8(const std::string& path);       // the raw 8-bit codes (HDR frames)
Image read_jpeg_linear(const std::string& path);  // through the sRGB curve (RTI captures)
float srgb_to_linear(float v);                    // v in [0, 1]

}  // namespace rf
