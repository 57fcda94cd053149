#include "image/exr.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#include <ImfTestFile.h>
#include <ImfThreading.h>
#include <half.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

void set_exr_threads(int n) { Imf::setGlobalThreadCount(n); }

std::string attr_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

// The header's "rf:<key>" string attributes, by key.
std::map<std::string, std::string> rf_attributes(const Imf::Header& h) {
  std::map<std::string, std::string> attrs;
  for (auto it = h.begin(); it != h.end(); ++it) {
    const std::string name = it.name();
    if (name.rfind("rf:", 0) != 0) continue;
    if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) attrs[name.substr(3)] = a->value();
  }
  return attrs;
}

// The file opened; the image's size and attributes from its header, and the pixels too when `pixels`.
Image read(const std::string& path, bool pixels) {
  if (!file_exists(path)) throw Error(path, "", "no such file");
  bool tiled = false;
  if (!Imf::isOpenExrFile(path.c_str(), tiled)) throw Error(path, "", "not an OpenEXR file");
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    Image img;
    img.width = dw.max.x - dw.min.x + 1;
    img.height = dw.max.y - dw.min.y + 1;
    img.attrs = rf_attributes(file.header());
    if (!pixels) return img;
    if (img.width <= 0 || img.height <= 0) throw Error(path, "", "empty data window");
    img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 0.f);
    const Imf::ChannelList& ch = file.header().channels();
    const bool has_rgb = ch.findChannel("R") && ch.findChannel("G") && ch.findChannel("B");
    const bool has_y = ch.findChannel("Y");
    if (!has_rgb && !has_y) throw Error(path, "channels", "needs R, G and B (or Y)");
    Imf::FrameBuffer fb;
    const size_t xs = 3 * sizeof(float), ys = xs * img.width;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c)
      fb.insert(has_rgb ? names[c] : "Y", Imf::Slice::Make(Imf::FLOAT, img.rgb.data() + c, dw, xs, ys));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return img;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path, "", std::string("cannot read OpenEXR: ") + e.what());
  }
}

}  // namespace

Image read_exr_header(const std::string& path) { return read(path, false); }

Image read_exr(const std::string& path) { return read(path, true); }

void write_exr(const std::string& path, const Image& img, PixelFormat format) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != static_cast<size_t>(img.width) * img.height * 3)
    throw Error(path, "", "image has no pixels or a wrong buffer size");
  // Encoded in memory, then written by write_bytes: OpenEXR writes its offset table in a destructor, which cannot
  // report a full disk.
  std::string bytes;
  {
    try {
      Imf::Header header(img.width, img.height);
      const Imf::PixelType pt = format == PixelFormat::half ? Imf::HALF : Imf::FLOAT;
      header.channels().insert("R", Imf::Channel(pt));
      header.channels().insert("G", Imf::Channel(pt));
      header.channels().insert("B", Imf::Channel(pt));
      for (const auto& [k, v] : img.attrs) header.insert("rf:" + k, Imf::StringAttribute(v));
      Imf::StdOSStream os;
      {  // the file is complete when it is destroyed
        Imf::OutputFile file(os, header);
        Imf::FrameBuffer fb;
        const Imath::Box2i dw = header.dataWindow();
        std::vector<half> halfs;
        const char* names[3] = {"R", "G", "B"};
        if (format == PixelFormat::half) {
          halfs.resize(img.rgb.size());
          for (size_t i = 0; i < img.rgb.size(); ++i) halfs[i] = half(img.rgb[i]);
          for (int c = 0; c < 3; ++c)
            fb.insert(names[c], Imf::Slice::Make(Imf::HALF, halfs.data() + c, dw, 3 * sizeof(half),
                                                 3 * sizeof(half) * img.width));
        } else {
          for (int c = 0; c < 3; ++c)
            fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, img.rgb.data() + c, dw, 3 * sizeof(float),
                                                 3 * sizeof(float) * img.width));
        }
        file.setFrameBuffer(fb);
        file.writePixels(img.height);
      }
      bytes = os.str();
    } catch (const std::exception& e) {
      throw Error(path, "", std::string("cannot write OpenEXR: ") + e.what());
    }
  }
  write_bytes(path, bytes);
}

bool exr_complete(const std::string& path, int width, int height, std::string* why) {
  try {
    Imf::InputFile f(path.c_str());
    const Imath::Box2i dw = f.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    if (width > 0 && (w != width || h != height)) {
      if (why)
        *why = "is " + std::to_string(w) + "x" + std::to_string(h) + ", not " + std::to_string(width) + "x" +
               std::to_string(height);
      return false;
    }
    // A file cut short lacks its last block of pixels (they are written in order): decode the last row only.
    bool whole = f.isComplete();
    if (whole) {
      std::vector<float> row(static_cast<size_t>(w) * 4);
      Imf::FrameBuffer fb;
      int c = 0;
      for (auto ch = f.header().channels().begin(); ch != f.header().channels().end() && c < 4; ++ch, ++c)
        fb.insert(ch.name(),  // y stride 0: every row lands in the one row buffer
                  Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(row.data() + c - static_cast<ptrdiff_t>(dw.min.x) * 4),
                             4 * sizeof(float), 0));
      f.setFrameBuffer(fb);
      try {
        f.readPixels(dw.max.y, dw.max.y);
      } catch (const std::exception&) {
        whole = false;
      }
    }
    if (!whole) {
      if (why) *why = "is cut short (not all its pixels are there)";
      return false;
    }
    return true;
  } catch (const std::exception&) {
    if (why) *why = "is not a readable OpenEXR image";
    return false;
  }
}

std::pair<int, int> exr_size(const std::string& path) {
  try {
    const Imath::Box2i dw = Imf::InputFile(path.c_str()).header().dataWindow();
    return {dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1};
  } catch (const std::exception& e) {
    throw Error(path, "", std::string("cannot read OpenEXR: ") + e.what());
  }
}

bool keep_existing_image(const std::string& tool, const std::string& path, int width, int height) {
  if (!file_exists(path)) return false;
  std::string why;
  if (exr_complete(path, width, height, &why)) return true;
  std::fprintf(stderr, "%s: %s: %s; captured again\n", tool.c_str(), path.c_str(), why.c_str());
  return false;
}

void check_finite(const Image& img, const std::string& path) {
  for (size_t i = 0; i < img.rgb.size(); ++i) {
    if (std::isfinite(img.rgb[i])) continue;
    const size_t p = i / 3;
    throw Error(path, "pixel (" + std::to_string(p % img.width) + ", " + std::to_string(p / img.width) + ")",
                std::string(std::isnan(img.rgb[i]) ? "is NaN" : "is infinite") + " in channel " + "RGB"[i % 3]);
  }
}

}  // namespace rf
