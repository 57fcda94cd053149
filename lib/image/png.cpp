#include "image/png.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

float linear_to_srgb(float v) {
  return v <= 0.0031308f ? 12.92f * v : static_cast<float>(1.055 * std::pow(v, 1 / 2.4) - 0.055);
}

Image8 tonemap_srgb8(const Image& img, double exposure_stops) {
  Image8 out;
  out.width = img.width, out.height = img.height;
  out.rgb.resize(img.rgb.size());
  const float scale = static_cast<float>(std::exp2(exposure_stops));
  for (size_t i = 0; i < img.rgb.size(); ++i) {
    const float v = img.rgb[i] * scale;
    const float c = std::isnan(v) ? 0.f : std::clamp(v, 0.f, 1.f);
    out.rgb[i] = static_cast<uint8_t>(std::lround(255 * linear_to_srgb(c)));
  }
  return out;
}

double auto_exposure(const Image& img, double percentile) {
  std::vector<float> peak;
  peak.reserve(img.rgb.size() / 3);
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    peak.push_back(std::max({img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]}));
  if (peak.empty()) return 0;
  const size_t k = std::min(peak.size() - 1, static_cast<size_t>(percentile / 100 * peak.size()));
  std::nth_element(peak.begin(), peak.begin() + k, peak.end());
  return peak[k] > 0 ? -std::log2(peak[k]) : 0;
}

namespace {
// The PNG encoded in memory (libpng's simplified API), for write_bytes.
std::string png_bytes(const std::string& path, int width, int height, png_uint_32 format, const void* pixels) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  p.width = width, p.height = height;
  p.format = format;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(p, size, 0, pixels, 0, nullptr))
    throw Error(path, "", std::string("cannot write PNG: ") + p.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&p, bytes.data(), &size, 0, pixels, 0, nullptr))
    throw Error(path, "", std::string("cannot write PNG: ") + p.message);
  bytes.resize(size);
  return bytes;
}
}  // namespace

void write_png(const std::string& path, const Image8& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != static_cast<size_t>(img.width) * img.height * 3)
    throw Error(path, "", "image has no pixels or a wrong buffer size");
  write_bytes(path, png_bytes(path, img.width, img.height, PNG_FORMAT_RGB, img.rgb.data()));
}

namespace {

// A PNG opened for reading (its header read): the caller sets the format and finishes or frees it.
png_image begin_png_read(const std::string& path) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str()))
    throw Error(path, "", std::string("not a readable PNG: ") + p.message);
  return p;
}

}  // namespace

Image8 read_png(const std::string& path) {
  png_image p = begin_png_read(path);
  p.format = PNG_FORMAT_RGB;
  Image8 out;
  out.width = static_cast<int>(p.width), out.height = static_cast<int>(p.height);
  out.rgb.resize(PNG_IMAGE_SIZE(p));
  if (!png_image_finish_read(&p, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&p);
    throw Error(path, "", std::string("cannot decode PNG: ") + p.message);
  }
  return out;
}

bool png_is_16bit(const std::string& path) {
  png_image p = begin_png_read(path);
  const bool linear = (p.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  png_image_free(&p);
  return linear;
}

Image read_png16_linear(const std::string& path) {
  png_image p = begin_png_read(path);
  p.format = PNG_FORMAT_LINEAR_RGB;
  std::vector<uint16_t> buf(PNG_IMAGE_SIZE(p) / 2);
  if (!png_image_finish_read(&p, nullptr, buf.data(), 0, nullptr)) {
    png_image_free(&p);
    throw Error(path, "", std::string("cannot decode PNG: ") + p.message);
  }
  Image img;
  img.width = static_cast<int>(p.width), img.height = static_cast<int>(p.height);
  img.rgb.resize(buf.size());
  for (size_t i = 0; i < buf.size(); ++i) img.rgb[i] = buf[i] / 65535.0f;
  return img;
}

void write_png16_linear(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != static_cast<size_t>(img.width) * img.height * 3)
    throw Error(path, "", "image has no pixels or a wrong buffer size");
  std::vector<uint16_t> buf(img.rgb.size());
  for (size_t i = 0; i < buf.size(); ++i)
    buf[i] =
        static_cast<uint16_t>(std::lround(65535 * std::clamp(std::isnan(img.rgb[i]) ? 0.f : img.rgb[i], 0.f, 1.f)));
  write_bytes(path, png_bytes(path, img.width, img.height, PNG_FORMAT_LINEAR_RGB, buf.data()));
}

}  // namespace rf
