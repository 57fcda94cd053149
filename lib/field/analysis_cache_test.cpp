#include "field/analysis_cache.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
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

std::vector<float> px(const AnalysisImage& a) { return {a.pixels.get(), a.pixels.get() + a.size()}; }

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
  AnalysisImage a = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(px(a), want.rgb);
  AnalysisImage b = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(px(b), want.rgb);
  EXPECT_EQ(b.width, 8);
  EXPECT_EQ(b.kernel, "narrow");
  // a hit is the entry mapped: its floats aligned after the kernel's name ("narrow", 6 bytes, padded to 8)
  EXPECT_EQ(reinterpret_cast<uintptr_t>(b.pixels.get()) % alignof(float), 0u);
  // an entry with bytes after its floats is not one this code wrote: a miss, and written again
  {
    std::ofstream more(cache + "/7.exr.f32", std::ios::binary | std::ios::app);
    more << "x";
  }
  AnalysisImage e = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(px(e), want.rgb);
  read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_TRUE(hit);
  // another box: not this entry
  read_analysis_image(p, nullptr, roi, 1, cache, &hit);
  EXPECT_FALSE(hit);
  // the image replaced (written to a temporary and renamed, as every tool does): the new pixels, never the old
  write_exr(p, ramp(20, 10, 3, "narrow"), PixelFormat::float32);
  AnalysisImage c = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(px(c), crop_and_box(read_field_image(p), roi, 2, p).rgb);
  // an entry cut short (a full disk, a kill between write and rename cannot leave one, but a user might)
  {
    std::ofstream cut(cache + "/7.exr.f32", std::ios::binary | std::ios::trunc);
    cut << "rfcache2";
  }
  AnalysisImage d = read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(px(d), px(c));
  // the checks against the field's first image: another size, another kernel, on a hit as on a miss
  read_analysis_image(p, nullptr, roi, 2, cache, &hit);
  ASSERT_TRUE(hit);
  Image other = ramp(30, 10, 1, "narrow");
  EXPECT_THROW(read_analysis_image(p, &other, roi, 2, cache), Error);
  Image wide = ramp(20, 10, 1, "wide");
  EXPECT_THROW(read_analysis_image(p, &wide, roi, 2, cache), Error);
  Image same = ramp(20, 10, 1, "narrow");
  EXPECT_EQ(px(read_analysis_image(p, &same, roi, 2, cache, &hit)), px(c));
  EXPECT_TRUE(hit);
}

}  // namespace
}  // namespace rf
