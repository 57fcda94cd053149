#include "image/png.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"

namespace rf {
namespace {

std::string tmp_png(const char* name) {
  static std::string d = [] {
    char t[] = "/tmp/rf-png-XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return d + "/" + name;
}

TEST(Png, SrgbCurveMatchesTheStandardAtKnownPoints) {
  // IEC 61966-2-1: 0.0031308 is the knee; 0.18 linear (mid grey) encodes to 0.4614; 1 to 1.
  EXPECT_NEAR(linear_to_srgb(0.0031308f), 0.04045f, 1e-5);
  EXPECT_NEAR(linear_to_srgb(0.18f), 0.46135f, 1e-4);
  EXPECT_FLOAT_EQ(linear_to_srgb(1.f), 1.f);
}

TEST(Png, TonemapClampsExposesAndRoundTripsThroughAFile) {
  Image img;
  img.width = 4, img.height = 2;
  img.rgb = {0,     0.09f, 0.5f,  2, -1, NAN, 0.18f, 0.18f, 0.18f, 1,    1,    1,
             0.25f, 0.25f, 0.25f, 4, 4,  4,   1e-4f, 1e-4f, 1e-4f, 0.5f, 0.5f, 0.5f};
  const Image8 p = tonemap_srgb8(img, 1.0);  // x2
  EXPECT_EQ(p.rgb[0], 0);
  EXPECT_EQ(p.rgb[1], std::lround(255 * linear_to_srgb(0.18f)));  // 0.09 x 2
  EXPECT_EQ(p.rgb[2], 255);                                       // 1.0
  EXPECT_EQ(p.rgb[3], 255);                                       // clamped
  EXPECT_EQ(p.rgb[4], 0);                                         // negative
  EXPECT_EQ(p.rgb[5], 0);                                         // NaN is black, not undefined
  write_png(tmp_png("a.png"), p);
  const Image8 q = read_png(tmp_png("a.png"));
  EXPECT_EQ(q.width, 4);
  EXPECT_EQ(q.height, 2);
  EXPECT_EQ(q.rgb, p.rgb);
}

TEST(Png, AutoExposurePutsThePercentileAtOne) {
  Image img;
  img.width = 100, img.height = 1;
  for (int i = 0; i < 100; ++i) img.rgb.insert(img.rgb.end(), {0.f, 0.01f * (i + 1), 0.f});
  // the 50th percentile of 0.01..1.00 is 0.51: 2^stops * 0.51 = 1
  EXPECT_NEAR(std::exp2(auto_exposure(img, 50)) * 0.51, 1.0, 1e-6);
}

TEST(Png, NotAPngIsAnErrorNamingTheFile) {
  std::ofstream(tmp_png("bad.png")) << "not a png";
  try {
    read_png(tmp_png("bad.png"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace rf
