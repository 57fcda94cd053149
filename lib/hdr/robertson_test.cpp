#include "hdr/robertson.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace rf {
namespace {

// A camera with a gamma-2.2 response saturating at exposure 1, and a scene of known radiance spanning 4.5 decades.
struct Synthetic {
  int w = 128, h = 96;
  std::vector<double> radiance;                     // w*h*3
  std::vector<double> times{1.0, 0.2, 0.06, 0.02};  // multiples of 20 ms, unequal ratios 5, 3.3, 3
  std::vector<Image8> frames;
  // noise: the virtual rig camera's photon noise (full well 20000 e- at exposure 1) and 4 e- read noise
  explicit Synthetic(bool even_codes_only = false, bool noise = false, int width = 128, int height = 96)
      : w(width), h(height) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> gauss;
    radiance.resize(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          radiance[(static_cast<size_t>(y) * w + x) * 3 + c] =
              std::pow(10.0, -3.0 + 4.5 * (x + w * y) / (w * h)) * (1 + 0.2 * c);
    for (double t : times) {
      Image8 f;
      f.width = w, f.height = h;
      f.rgb.resize(radiance.size());
      for (size_t k = 0; k < radiance.size(); ++k) {
        double e = radiance[k] * t;
        if (noise) e += std::sqrt(e / 20000 + 16.0 / 20000 / 20000) * gauss(rng);
        e = std::clamp(e, 0.0, 1.0);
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

// The camera's own f^-1, z -> (z / 128)^2.2 (normalised at mid-grey like a recovered one).
Response true_response() {
  Response truth;
  for (auto& ch : truth.inv)
    for (int z = 0; z < kCodes; ++z) ch[z] = std::pow(z / 128.0, 2.2);
  return truth;
}

// The mean relative error of the merge with `r` against the known radiance, over well-exposed samples (some frame
// sees them at codes 20-235), after one scale (the response fixes radiance up to one: f^-1(128) = 1), and the
// worst difference from the merge with the true response.
struct MergeError {
  double mean = 0, worst_vs_truth = 0;
};
MergeError merge_error(const Synthetic& s, const Response& r) {
  const Image x = merge_robertson(s.bracket(), r, nullptr);
  const Image xt = merge_robertson(s.bracket(), true_response(), nullptr);
  std::vector<double> ratio, vs_truth;
  for (size_t k = 0; k < s.radiance.size(); ++k) {
    bool well = false;
    for (const auto& f : s.frames) well = well || (f.rgb[k] >= 20 && f.rgb[k] <= 235);
    if (!well) continue;
    ratio.push_back(x.rgb[k] / s.radiance[k]);
    vs_truth.push_back(x.rgb[k] / xt.rgb[k]);
  }
  EXPECT_GT(ratio.size(), s.radiance.size() / 2);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double scale = median(ratio), scale_t = median(vs_truth);
  MergeError e;
  for (size_t i = 0; i < ratio.size(); ++i) {
    e.mean += std::abs(ratio[i] / scale - 1) / ratio.size();
    e.worst_vs_truth = std::max(e.worst_vs_truth, std::abs(vs_truth[i] / scale_t - 1));
  }
  return e;
}

TEST(Robertson, RecoversKnownRadianceWithinOnePercent) {
  const Synthetic s;
  const Calibration cal = calibrate_robertson({s.bracket()});
  EXPECT_TRUE(cal.converged) << cal.change;
  // 8-bit quantisation alone errs by up to 2.2 x 0.5 / z per frame (5.5% at code 20), whatever the response: the
  // same merge with the true response is off by 0.72% on average and 5.5% at worst. So: the mean error is held
  // to 1%, and what the recovered response adds (its merge against the true response's, pixel by pixel) to 1%.
  const MergeError e = merge_error(s, cal.response);
  std::printf(
      "      Robertson on a known scene: mean relative error %.2e; against the true response's merge %.2e at "
      "worst; %d iterations\n",
      e.mean, e.worst_vs_truth, cal.iterations);
  EXPECT_LT(e.mean, 0.01);
  EXPECT_LT(e.worst_vs_truth, 0.01);  // measured: 0.03% (0.54% without the smoothness prior)
  // the recovered response follows the true one, z -> (z / 255)^2.2, normalised at 128
  for (int z : {32, 64, 192, 240})
    EXPECT_NEAR(cal.response.inv[1][z], std::pow(z / 128.0, 2.2), 0.02 * std::pow(z / 128.0, 2.2));
}

TEST(Robertson, TheSmoothnessPriorTamesOneSmallNoisyBracket) {
  // One 64 x 48 bracket with camera noise: Robertson's update alone fits the noise (its fixed point wiggles from
  // code to code); the prior on the second differences keeps the curve smooth.
  const Synthetic s(false, true, 64, 48);
  const Calibration plain = calibrate_robertson({s.bracket()}, 100, 1e-3, 0);
  const Calibration smooth = calibrate_robertson({s.bracket()});
  const MergeError ep = merge_error(s, plain.response), es = merge_error(s, smooth.response);
  double dev_p = 0, dev_s = 0;  // the response's largest relative deviation from the truth over codes 32-240
  for (int z = 32; z <= 240; ++z) {
    const double t = std::pow(z / 128.0, 2.2);
    dev_p = std::max(dev_p, std::abs(plain.response.inv[1][z] / t - 1));
    dev_s = std::max(dev_s, std::abs(smooth.response.inv[1][z] / t - 1));
  }
  const double floor = merge_error(s, true_response()).mean;  // the noise's own share: the merge with the true response
  std::printf(
      "      one noisy 64x48 bracket: merged radiance %.2e (update alone %.2e, true response %.2e); response off "
      "by %.2e at worst over codes 32-240 (update alone %.2e)\n",
      es.mean, ep.mean, floor, dev_s, dev_p);
  EXPECT_LT(dev_s, 0.01);       // measured 0.26%
  EXPECT_LT(dev_s, dev_p / 3);  // measured 1.9% without the prior
  EXPECT_LT(es.mean, 1.02 * floor);
  EXPECT_LT(es.mean, ep.mean);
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
