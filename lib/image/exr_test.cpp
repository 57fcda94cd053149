#include "image/exr.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "core/error.hpp"

namespace rf {
namespace {

std::string tmpdir() {
  static std::string d = [] {
    char t[] = "/tmp/rf-exr-XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return d;
}

Image ramp(int w, int h) {
  Image img;
  img.width = w, img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = static_cast<float>(std::pow(1.37, static_cast<double>(i % 97) - 40));
  return img;
}

TEST(Exr, FloatRoundTripIsExact) {
  const Image a = ramp(33, 17);
  const std::string p = tmpdir() + "/f.exr";
  write_exr(p, a, PixelFormat::float32);
  const Image b = read_exr(p);
  ASSERT_EQ(b.width, 33);
  ASSERT_EQ(b.height, 17);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Exr, HalfRoundTripWithinHalfPrecision) {
  const Image a = ramp(20, 10);
  const std::string p = tmpdir() + "/h.exr";
  write_exr(p, a, PixelFormat::half);
  const Image b = read_exr(p);
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    if (a.rgb[i] < 6.1e-5f || a.rgb[i] > 65504.f) continue;    // outside half's normal range
    EXPECT_NEAR(b.rgb[i], a.rgb[i], a.rgb[i] * (1.0 / 2048));  // 11-bit significand: half an ulp
  }
}

TEST(Exr, NotAnExrAndTruncatedAreErrorsNamingTheFile) {
  const std::string junk = tmpdir() + "/junk.exr";
  std::ofstream(junk) << "this is not an image";
  try {
    read_exr(junk);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), junk);
    EXPECT_NE(std::string(e.what()).find("not an OpenEXR"), std::string::npos);
  }
  const std::string full = tmpdir() + "/full.exr", cut = tmpdir() + "/cut.exr";
  write_exr(full, ramp(64, 64), PixelFormat::float32);
  std::ifstream in(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(read_exr(cut), Error);
  EXPECT_THROW(read_exr(tmpdir() + "/missing.exr"), Error);
}

TEST(Exr, CheckFiniteNamesThePixel) {
  Image a = ramp(4, 3);
  EXPECT_NO_THROW(check_finite(a, "x.exr"));
  a.at(2, 1)[1] = std::numeric_limits<float>::quiet_NaN();
  try {
    check_finite(a, "x.exr");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "x.exr: pixel (2, 1): is NaN in channel G");
  }
}

}  // namespace
}  // namespace rf
