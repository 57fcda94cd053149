// OpenEXR images as linear float RGB. Reads half or float R,G,B (or a single Y channel);
// writes half or float. Uses OpenEXR's own thread pool.
#pragma once
#include <string>
#include <utility>

#include "image/image.hpp"

namespace rf {

enum class PixelFormat { half, float32 };

void set_exr_threads(int n);
// A double as an attribute string that reads back to the same value (17 significant digits).
std::string attr_number(double v);
Image read_exr(const std::string& path);
// The size and attributes only, no pixels (rgb empty).
Image read_exr_header(const std::string& path);
void write_exr(const std::string& path, const Image& img, PixelFormat format);

// Whether path is an OpenEXR image with all its pixels there (a file cut short by a crash or a full disk is not) and,
// when width > 0, of width x height. Reads the header and the offset table only; *why says what is wrong.
bool exr_complete(const std::string& path, int width, int height, std::string* why);
// Width and height from the header only.
std::pair<int, int> exr_size(const std::string& path);

// An image a capture step may keep ("already there"): missing gives false; there but not complete or of another size
// gives false with one line on stderr ("tool: path: ...; captured again"), so that the step captures it again.
bool keep_existing_image(const std::string& tool, const std::string& path, int width, int height);

// Throws rf::Error naming the first NaN or Inf pixel.
void check_finite(const Image& img, const std::string& path);

}  // namespace rf
