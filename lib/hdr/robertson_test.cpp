#include "hdr/robertson.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rf {
namespace {

// A camera with a gamma-2.2 response saturating at exposure 1, and a scene of known radiance spanning 4.5 decades.
struct Synthetic {
  int w = 128, h = 96;
  std::vector<double> radiance;  // w*h*3
  std::vector<double> times{1.0, 0.2, 0.06, 0.02};  // multiples of 20 ms, unequal ratios 5, 3.3, 3
  std::vector<Image8> frames;
  Synthetic(bool even_codes_only = false) {
    radiance.resize(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          radiance[(static_cast<size_t>(y) * w + x) * 3 + c] = std::pow(10.0, -3.0 + 4.5 * (x + w * y) / (w * h)) * (1 + 0.2 * c);
    for (double t : times) {
      Image8 f;
      f.width = w, f.height = h;
      f.rgb.resize(radiance.size());
      for (size_t k = 0; k < radiance.size(); ++k) {
        const double e = std::min(1.0, radiance[k] * t);
        int z = static_cast<int>(std::lround(255 * std::pow(e, 1 / 2.2)));
        if (even_codes_only) z &= ~1;
        f.rgb[k] = static_cast<uint8_t>(std::clamp(z, 0, 255));
      }
      frames.push_back(f);
    }
  }
  std::vector<Frame> bracket() const {
    std::vector<Frame> b;
    for (size_t i = 0; i < frames.size(); ++i) b.push_back({&frames[i], times[i]});
    return b;
  }
};

TEST(Robertson, RecoversKnownRadianceWithinOnePercent) {
  const Synthetic s;
  const Calibration cal = calibrate_robertson({s.bracket()});
  EXPECT_TRUE(cal.converged) << cal.change;
  MergeStats st;
  const Image x = merge_robertson(s.bracket(), cal.response, &st);
  // the response fixes radiance up to one scale (f^-1(128) = 1): take it as the median ratio
  // Well exposed: some frame sees the pixel at codes 20-235. 8-bit quantisation alone errs there by up to
  // 2.2 x 0.5 / z per frame (5.5% at code 20), whatever the response: the same merge with the true response is off
  // by 0.72% on average and 5.5% at worst. So: the mean error is held to 1%, and what the recovered response adds
  // (its merge against the true response's, pixel by pixel) to 1%.
  Response truth;
  for (auto& ch : truth.inv)
    for (int z = 0; z < kCodes; ++z) ch[z] = std::pow(z / 128.0, 2.2);
  const Image xt = merge_robertson(s.bracket(), truth, nullptr);
  std::vector<double> ratio, vs_truth;
  for (size_t k = 0; k < s.radiance.size(); ++k) {
    bool well = false;
    for (const auto& f : s.frames) well = well || (f.rgb[k] >= 20 && f.rgb[k] <= 235);
    if (!well) continue;
    ratio.push_back(x.rgb[k] / s.radiance[k]);
    vs_truth.push_back(x.rgb[k] / xt.rgb[k]);
  }
  ASSERT_GT(ratio.size(), s.radiance.size() / 2);
  // the response fixes radiance up to one scale (f^-1(128) = 1): take it as the median ratio
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double scale = median(ratio), scale_t = median(vs_truth);
  double mean = 0, worst_vs_truth = 0;
  for (size_t i = 0; i < ratio.size(); ++i) {
    mean += std::abs(ratio[i] / scale - 1) / ratio.size();
    worst_vs_truth = std::max(worst_vs_truth, std::abs(vs_truth[i] / scale_t - 1));
  }
  std::printf("      Robertson on a known scene: mean relative error %.2e; against the true response's merge %.2e at "
              "worst; %d iterations\n", mean, worst_vs_truth, cal.iterations);
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(worst_vs_truth, 0.01);  // measured: 0.54%, at the darkest well-exposed codes
  // the recovered response follows the true one, z -> (z / 255)^2.2, normalised at 128
  for (int z : {32, 64, 192, 240})
    EXPECT_NEAR(cal.response.inv[1][z], std::pow(z / 128.0, 2.2), 0.02 * std::pow(z / 128.0, 2.2));
}

TEST(Robertson, SaturatedAndBlackPixelsAreCountedNotZeroed) {
  Image8 bright, dark;
  bright.width = dark.width = 2, bright.height = dark.height = 1;
  bright.rgb = {255, 255, 255, 0, 0, 0};
  dark.rgb = {255, 255, 255, 0, 0, 0};
  const std::vector<Frame> b{{&bright, 1.0}, {&dark, 0.25}};
  MergeStats st;
  const Image x = merge_robertson(b, linear_response(), &st);
  EXPECT_EQ(st.saturated, 1);
  EXPECT_EQ(st.underexposed, 1);
  EXPECT_NEAR(x.rgb[0], (255 / 128.0) / 0.25, 1e-5);  // saturated everywhere: the shortest exposure's estimate
  EXPECT_EQ(x.rgb[3], 0.f);
}

TEST(Robertson, CodesThatNeverOccurStayFiniteAndMonotone) {
  const Synthetic s(true);  // only even codes
  const Calibration cal = calibrate_robertson({s.bracket()});
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(cal.codes_seen[c], 128);
    for (int z = 1; z < kCodes; ++z) {
      ASSERT_TRUE(std::isfinite(cal.response.inv[c][z]));
      EXPECT_GE(cal.response.inv[c][z], cal.response.inv[c][z - 1]);
    }
  }
  EXPECT_TRUE(cal.converged);
  EXPECT_LT(cal.iterations, 30);
}

}  // namespace
}  // namespace rf
