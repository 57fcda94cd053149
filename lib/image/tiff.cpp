#include "image/tiff.hpp"

#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

Image read_tiff16_linear(const std::string& path) {
  TIFFSetErrorHandler(nullptr);
  TIFFSetWarningHandler(nullptr);
  std::unique_ptr<TIFF, void (*)(TIFF*)> t(TIFFOpen(path.c_str(), "r"), &TIFFClose);
  if (!t) throw Error(path, "", "not a readable TIFF");
  uint32_t w = 0, h = 0;
  uint16_t bits = 0, spp = 1, planar = PLANARCONFIG_CONTIG;
  TIFFGetField(t.get(), TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(t.get(), TIFFTAG_IMAGELENGTH, &h);
  TIFFGetFieldDefaulted(t.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(t.get(), TIFFTAG_SAMPLESPERPIXEL, &spp);
  TIFFGetFieldDefaulted(t.get(), TIFFTAG_PLANARCONFIG, &planar);
  if (bits != 16) throw Error(path, "", "has " + std::to_string(bits) + " bits per sample; linear frames need 16");
  if ((spp != 1 && spp != 3 && spp != 4) || planar != PLANARCONFIG_CONTIG)
    throw Error(path, "", "is not grey or interleaved RGB(A)");
  Image img;
  img.width = static_cast<int>(w), img.height = static_cast<int>(h);
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  std::vector<uint16_t> row(static_cast<size_t>(w) * spp);
  for (uint32_t y = 0; y < h; ++y) {
    if (TIFFReadScanline(t.get(), row.data(), y) < 0) throw Error(path, "", "cannot decode row " + std::to_string(y));
    for (uint32_t x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y)[c] = row[static_cast<size_t>(x) * spp + (spp == 1 ? 0 : c)] / 65535.0f;
  }
  return img;
}

void write_tiff16_linear(const std::string& path, const Image& img) {
  write_atomic(path, [&](const std::string& tmp) {
    std::unique_ptr<TIFF, void (*)(TIFF*)> t(TIFFOpen(tmp.c_str(), "w"), &TIFFClose);
    if (!t) throw Error(path, "", "cannot write TIFF");
    TIFFSetField(t.get(), TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(img.width));
    TIFFSetField(t.get(), TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(img.height));
    TIFFSetField(t.get(), TIFFTAG_BITSPERSAMPLE, 16);
    TIFFSetField(t.get(), TIFFTAG_SAMPLESPERPIXEL, 3);
    TIFFSetField(t.get(), TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
    TIFFSetField(t.get(), TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    std::vector<uint16_t> row(static_cast<size_t>(img.width) * 3);
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width * 3; ++x)
        row[x] = static_cast<uint16_t>(
            std::lround(65535 * std::clamp(img.rgb[static_cast<size_t>(y) * img.width * 3 + x], 0.f, 1.f)));
      if (TIFFWriteScanline(t.get(), row.data(), y) < 0) throw Error(path, "", "cannot write TIFF");
    }
    if (TIFFFlush(t.get()) != 1) throw Error(path, "", "cannot write TIFF (is the disk full?)");
  });
}

}  // namespace rf
