#include "image/jpeg.hpp"

#include <jpeglib.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>

#include "core/error.hpp"

namespace rf {
namespace {
struct ErrorMgr {
  jpeg_error_mgr pub;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};
void on_error(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<ErrorMgr*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  longjmp(e->jump, 1);
}
// libjpeg goes on through damaged data (a file cut short, corrupt entropy data) with a warning on stderr and grey
// or repeated pixels in place of the image: here a warning is an error, so a damaged photograph is never read as
// if it were whole.
void on_message(j_common_ptr cinfo, int level) {
  if (level < 0) on_error(cinfo);
}
}  // namespace

float srgb_to_linear(float v) {
  return v <= 0.04045f ? v / 12.92f : static_cast<float>(std::pow((v + 0.055) / 1.055, 2.4));
}

Image8 read_jpeg8(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw Error(path, "", "no such file");
  jpeg_decompress_struct cinfo;
  ErrorMgr err;
  cinfo.err = jpeg_std_error(&err.pub);
  err.pub.error_exit = on_error;
  err.pub.emit_message = on_message;
  Image8 img;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    throw Error(path, "", std::string("cannot read JPEG (damaged or not a JPEG file): ") + err.message);
  }
  jpeg_create_decompress(&cinfo);
  jpeg_stdio_src(&cinfo, f.get());
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  img.width = static_cast<int>(cinfo.output_width);
  img.height = static_cast<int>(cinfo.output_height);
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  while (cinfo.output_scanline < cinfo.output_height) {
    unsigned char* p = img.rgb.data() + static_cast<size_t>(cinfo.output_scanline) * img.width * 3;
    jpeg_read_scanlines(&cinfo, &p, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return img;
}

Image read_jpeg_linear(const std::string& path) {
  const Image8 codes = read_jpeg8(path);
  Image img;
  img.width = codes.width, img.height = codes.height;
  img.rgb.resize(codes.rgb.size());
  float lut[256];
  for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(i / 255.0f);
  for (size_t i = 0; i < codes.rgb.size(); ++i) img.rgb[i] = lut[codes.rgb[i]];
  return img;
}

}  // namespace rf
