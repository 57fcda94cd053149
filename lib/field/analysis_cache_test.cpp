#include "field/analysis_cache.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "core/error.hpp"

namespace rf {
namespace {

Image ramp(int w, int h, float scale, const std::string& kernel) {
  Image img;
  img.width = w, img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = scale * static_cast<float>(i % 97) / 7.f;
  img.attrs["kernel"] = kernel;
  return img;
}

// A miss reads the EXR and writes the entry; a hit returns the same floats; a replaced image, a cut entry, another
// region or box miss again; the size and kernel checks of read_field_image hold on a hit too.
TEST(AnalysisCache, NeverDisagreesWithTheImages) {
  char t[] = "/tmp/rf-cache-XXXXXX";
  const std::string dir = mkdtemp(t), cache = dir + "/cache", p = dir + "/7.exr";
  ::mkdir(cache.c_str(), 0755);
  write_exr(p, ramp(20, 10, 1, "narrow"), PixelFormat::float32);
  const Roi roi{2, 1, 16, 8};
  const Image want = crop_and_box(read_field_image(p), roi, 2, p);
  bool hit = true;
  Image a = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(a.rgb, want.rgb);
  Image b = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(b.rgb, want.rgb);
  EXPECT_EQ(b.width, 8);
  EXPECT_EQ(b.attrs.at("kernel"), "narrow");
  // another box: not this entry
  read_analysis_image(p, nullptr, roi, 1, cache, &hit);
  EXPECT_FALSE(hit);
  // the image replaced (written to a temporary and renamed, as every tool does): the new pixels, never the old
  write_exr(p, ramp(20, 10, 3, "narrow"), PixelFormat::float32);
  Image c = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(c.rgb, crop_and_box(read_field_image(p), roi, 2, p).rgb);
  // an entry cut short (a full disk, a kill between write and rename cannot leave one, but a user might)
  { std::ofstream cut(cache + "/7.exr.f32", std::ios::binary | std::ios::trunc); cut << "rfcache1"; }
  Image d = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(d.rgb, c.rgb);
  // the checks against the field's first image: another size, another kernel, on a hit as on a miss
  read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  ASSERT_TRUE(hit);
  Image other = ramp(30, 10, 1, "narrow");
  EXPECT_THROW(read_analysis_image(p, &other, roi, 2, cache), Error);
  Image wide = ramp(20, 10, 1, "wide");
  EXPECT_THROW(read_analysis_image(p, &wide, roi, 2, cache), Error);
  Image same = ramp(20, 10, 1, "narrow");
  EXPECT_EQ(read_analysis_image(p, &same, roi, 2, cache, &hit).rgb, c.rgb);
  EXPECT_TRUE(hit);
}

}  // namespace
}  // namespace rf
