#include "field/analysis_cache.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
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

std::string bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// What a capture step stores from the pixels it wrote is, byte for byte, the entry the analysis writes after decoding
// the file (float and half files, the whole image and a boxed region), and the analysis then hits it; a non-finite
// pixel stores nothing (the analysis names it when it decodes the file); an image that is not there is an error.
TEST(AnalysisCache, StoredAtCaptureIsTheEntryTheAnalysisWrites) {
  char t[] = "/tmp/rf-cache-XXXXXX";
  const std::string dir = mkdtemp(t), ours = dir + "/ours", theirs = dir + "/theirs";
  ::mkdir(ours.c_str(), 0755), ::mkdir(theirs.c_str(), 0755);
  Image img = ramp(20, 10, 1, "narrow");
  img.rgb[5] = 1.0e-3f + 1.0e-9f;  // not a half: rounded as the file keeps it
  img.attrs["id"] = "3";
  int n = 0;
  for (const PixelFormat format : {PixelFormat::float32, PixelFormat::half})
    for (const auto& [roi, box] : {std::pair{Roi{}, 1}, std::pair{Roi{2, 1, 16, 8}, 2}}) {
      const std::string p = dir + "/" + std::to_string(++n) + ".exr", name = "/" + std::to_string(n) + ".exr.f32";
      write_exr(p, img, format);
      store_analysis_image(p, img, format, roi, box, ours);
      bool hit = true;
      const AnalysisImage decoded = read_analysis_image(p, nullptr, roi, box, theirs, &hit);
      ASSERT_FALSE(hit);
      EXPECT_EQ(bytes(ours + name), bytes(theirs + name)) << n;
      EXPECT_GT(bytes(ours + name).size(), decoded.size() * sizeof(float));
      EXPECT_EQ(px(read_analysis_image(p, nullptr, roi, box, ours, &hit)), px(decoded));
      EXPECT_TRUE(hit) << n;
    }
  store_analysis_image(dir + "/1.exr", img, PixelFormat::float32, Roi{}, 1, "");  // no cache: nothing, no error
  Image bad = img;
  bad.rgb[7] = 1e5f;  // finite as a float, infinite as a half
  write_exr(dir + "/9.exr", bad, PixelFormat::half);
  store_analysis_image(dir + "/9.exr", bad, PixelFormat::half, Roi{}, 1, ours);
  EXPECT_FALSE(std::ifstream(ours + "/9.exr.f32").good());
  EXPECT_THROW(store_analysis_image(dir + "/missing.exr", img, PixelFormat::float32, Roi{}, 1, ours), Error);
}

AnalysisImage held(std::vector<float> v, int w, int h) {
  AnalysisImage a;
  a.width = w, a.height = h;
  auto p = std::make_shared<std::vector<float>>(std::move(v));
  a.pixels = std::shared_ptr<const float>(p, p->data());
  return a;
}

// The eight-lane sum against a compensated long-double sum, on hard cases: terms from 1e-6 to 1e6 with both signs, a
// size that is not a multiple of 8 (the tail), a black image, a 453x224 image (the paper's resolution); and it is
// symmetric to the bit.
TEST(AnalysisCache, InnerProductIsTheSumToRounding) {
  for (const auto& [w, h] : {std::pair{7, 11}, std::pair{1, 1}, std::pair{453, 224}}) {
    const size_t n = static_cast<size_t>(w) * h * 3;
    std::vector<float> x(n), y(n), zero(n, 0.f);
    uint32_t state = 12345;
    auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
    for (size_t i = 0; i < n; ++i) {
      x[i] = static_cast<float>(std::pow(10.0, 12 * next() - 6) * (next() < 0.3 ? -1 : 1));
      y[i] = static_cast<float>(std::pow(10.0, 12 * next() - 6));
    }
    long double sum = 0, c = 0, abs = 0;  // Kahan
    for (size_t i = 0; i < n; ++i) {
      const long double t = static_cast<long double>(x[i]) * y[i], u = t - c, v = sum + u;
      c = (v - sum) - u, sum = v, abs += t < 0 ? -t : t;
    }
    const AnalysisImage a = held(x, w, h), b = held(y, w, h), black = held(zero, w, h);
    const double got = inner_product(a, b);
    EXPECT_LE(std::abs(got - static_cast<double>(sum)), 1e-15 * static_cast<double>(abs) * (1 + n / 8.0))
        << w << "x" << h;
    EXPECT_EQ(got, inner_product(b, a));
    EXPECT_EQ(inner_product(a, black), 0.0);
  }
}

// The blocked, vectorised pass gives every pair the number the plain eight-lane loop gives, to the bit: sizes below
// one block, not a multiple of 8, and several blocks (453x224); a partner listed twice; the image with itself.
TEST(AnalysisCache, InnerProductsAreThePlainLoopsToTheBit) {
  auto plain = [](const std::vector<float>& x, const std::vector<float>& y) {
    const size_t n = x.size(), whole = n - n % 8;
    double s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < whole; i += 8)
      for (size_t l = 0; l < 8; ++l) s[l] += static_cast<double>(x[i + l]) * y[i + l];
    for (size_t i = whole; i < n; ++i) s[i - whole] += static_cast<double>(x[i]) * y[i];
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
  };
  for (const auto& [w, h] : {std::pair{7, 11}, std::pair{1, 2}, std::pair{453, 224}, std::pair{683, 3}}) {
    const size_t n = static_cast<size_t>(w) * h * 3;
    uint32_t state = 777;
    auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
    std::vector<std::vector<float>> px(4, std::vector<float>(n));
    for (auto& p : px)
      for (auto& v : p) v = static_cast<float>(std::pow(10.0, 8 * next() - 4) * (next() < 0.2 ? -1 : 1));
    std::vector<AnalysisImage> img;
    for (const auto& p : px) img.push_back(held(p, w, h));
    const std::vector<const AnalysisImage*> partners{&img[1], &img[2], &img[0], &img[3], &img[1]};
    std::vector<double> out(partners.size());
    inner_products(img[0], partners, out.data());
    const int want[] = {1, 2, 0, 3, 1};
    for (size_t k = 0; k < partners.size(); ++k) {
      EXPECT_EQ(out[k], plain(px[0], px[want[k]])) << w << "x" << h << " partner " << k;
      EXPECT_EQ(out[k], inner_product(img[0], *partners[k]));
    }
  }
}

// A streamed entry gives every inner product, its own included, as the mapped image does, to the bit: one block and
// a tail (683x3), several blocks of 32768 floats and a tail (1001x13), several and no tail (453x224). And a streamed
// entry is refused, with nothing computed, where a mapped one is missed: no cache, no entry, a replaced image, an
// entry cut short, another region, another kernel.
TEST(AnalysisCache, StreamedIsTheMappedToTheBit) {
  char t[] = "/tmp/rf-cache-XXXXXX";
  const std::string dir = mkdtemp(t), cache = dir + "/cache";
  ::mkdir(cache.c_str(), 0755);
  uint32_t state = 99;
  auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
  for (const auto& [w, h] : {std::pair{683, 3}, std::pair{1001, 13}, std::pair{453, 224}}) {
    std::vector<AnalysisImage> img;
    for (int k = 0; k < 3; ++k) {
      Image im = ramp(w, h, 1, "narrow");
      for (float& v : im.rgb) v = static_cast<float>(std::pow(10.0, 8 * next() - 4) * (next() < 0.2 ? -1 : 1));
      const std::string p = dir + "/" + std::to_string(k) + ".exr";
      write_exr(p, im, PixelFormat::float32);
      read_analysis_image(p, nullptr, Roi{}, 1, cache);  // the entry written
      bool hit = false;
      img.push_back(read_analysis_image(p, nullptr, Roi{}, 1, cache, &hit));
      ASSERT_TRUE(hit);
    }
    const std::vector<const AnalysisImage*> partners{&img[1], &img[2], &img[1]};
    std::vector<double> mapped(3), streamed(3, -1);
    inner_products(img[0], partners, mapped.data());
    double self = -1;
    const Image like = ramp(w, h, 1, "narrow");
    ASSERT_TRUE(stream_inner_products(dir + "/0.exr", &like, Roi{}, 1, cache, partners, streamed.data(), &self));
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(streamed[k], mapped[k]) << w << "x" << h << " partner " << k;
    EXPECT_EQ(self, inner_product(img[0], img[0])) << w << "x" << h;
    ASSERT_TRUE(stream_inner_products(dir + "/0.exr", nullptr, Roi{}, 1, cache, partners, streamed.data()));
    EXPECT_EQ(streamed[0], mapped[0]);
  }
  std::vector<double> out(1, -1);
  const std::string p = dir + "/0.exr", entry = cache + "/0.exr.f32";
  const AnalysisImage other = read_analysis_image(dir + "/1.exr", nullptr, Roi{}, 1, cache);
  const std::vector<const AnalysisImage*> one{&other};
  EXPECT_FALSE(stream_inner_products(p, nullptr, Roi{}, 1, "", one, out.data()));                  // no cache
  EXPECT_FALSE(stream_inner_products(dir + "/9.exr", nullptr, Roi{}, 1, cache, one, out.data()));  // no image
  EXPECT_FALSE(stream_inner_products(p, nullptr, Roi{0, 0, 10, 10}, 1, cache, one, out.data()));   // no such entry
  const Image wide = ramp(453, 224, 1, "wide"), bigger = ramp(454, 224, 1, "narrow");
  EXPECT_FALSE(stream_inner_products(p, &wide, Roi{}, 1, cache, one, out.data()));    // another kernel
  EXPECT_FALSE(stream_inner_products(p, &bigger, Roi{}, 1, cache, one, out.data()));  // another size
  ::truncate(entry.c_str(), static_cast<off_t>(bytes(entry).size() - 4));
  EXPECT_FALSE(stream_inner_products(p, nullptr, Roi{}, 1, cache, one, out.data()));  // cut short
  read_analysis_image(p, nullptr, Roi{}, 1, cache);                                   // written again
  ASSERT_TRUE(stream_inner_products(p, nullptr, Roi{}, 1, cache, one, out.data()));
  EXPECT_EQ(out[0], inner_product(read_analysis_image(p, nullptr, Roi{}, 1, cache), other));
  write_exr(p, ramp(453, 224, 2, "narrow"), PixelFormat::float32);  // replaced
  out[0] = -1;
  EXPECT_FALSE(stream_inner_products(p, nullptr, Roi{}, 1, cache, one, out.data()));
  EXPECT_EQ(out[0], -1);  // nothing computed
}

}  // namespace
}  // namespace rf
