// 8-bit sRGB PNG for looking at results (reports, the viewer's tests): linear float RGB tone-mapped by an
// exposure in stops, clamped, encoded with the sRGB curve. PNG I/O is libpng's simplified API.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace rf {

float linear_to_srgb(float v);  // v in [0, 1]
// code = round(255 * srgb(clamp(linear * 2^exposure_stops, 0, 1)))
Image8 tonemap_srgb8(const Image& img, double exposure_stops);
// Stops that put the given percentile of the pixels' largest channel at 1 (for --auto exposure).
double auto_exposure(const Image& img, double percentile);

void write_png(const std::string& path, const Image8& img);  // atomic, like every output
Image8 read_png(const std::string& path);                    // any PNG, as 8-bit RGB

// 16-bit PNGs hold linear values (a camera's raw-derived frames): 0-65535 for 0-1, no curve.
bool png_is_16bit(const std::string& path);
Image read_png16_linear(const std::string& path);                    // values in [0, 1]
void write_png16_linear(const std::string& path, const Image& img);  // clamped to [0, 1]

}  // namespace rf
