#include "capture/shoot.hpp"

#include <gphoto2/gphoto2-result.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "device/gphoto.hpp"
#include "sim/camera.hpp"

namespace rf {
namespace {

TEST(Shoot, ExposureLabelsAndFlicker) {
  EXPECT_EQ(exposure_label(0.02), "1/50");
  EXPECT_EQ(exposure_label(0.2), "1/5");
  EXPECT_EQ(exposure_label(0.08), "0.08");
  EXPECT_EQ(exposure_label(1), "1");
  EXPECT_EQ(exposure_label(2.5), "2.5");
  EXPECT_TRUE(flicker_safe(0.02));
  EXPECT_TRUE(flicker_safe(1.0));
  EXPECT_FALSE(flicker_safe(0.025));  // 1/40 s: half a mains period short of a whole number
  EXPECT_FALSE(flicker_safe(0.01));
}

TEST(Gphoto, ShutterLabelsAndTheNearestChoice) {
  EXPECT_DOUBLE_EQ(shutter_seconds("1/50"), 0.02);
  EXPECT_DOUBLE_EQ(shutter_seconds("0.3"), 0.3);
  EXPECT_DOUBLE_EQ(shutter_seconds("2"), 2);
  EXPECT_DOUBLE_EQ(shutter_seconds("2s"), 2);
  EXPECT_DOUBLE_EQ(shutter_seconds("30\""), 30);
  EXPECT_TRUE(std::isnan(shutter_seconds("bulb")));
  EXPECT_TRUE(std::isnan(shutter_seconds("1/0")));
  const std::vector<std::string> choices{"bulb", "30", "1", "1/4", "1/13", "1/50", "1/60", "1/4000"};
  EXPECT_EQ(nearest_shutter(choices, 0.02), 5);    // exact
  EXPECT_EQ(nearest_shutter(choices, 0.0185), 5);  // 1/50 is nearer than 1/60 in log time
  EXPECT_EQ(nearest_shutter(choices, 0.018), 6);   // and here 1/60 is
  EXPECT_EQ(nearest_shutter(choices, 0.08), 4);    // 1/13 = 0.077
  EXPECT_EQ(nearest_shutter(choices, 1e-5), 7);
  EXPECT_EQ(nearest_shutter({"bulb", "auto"}, 0.02), -1);
}

TEST(Gphoto, ABusyCameraIsRetriedThenGivenUp) {
  int calls = 0;
  EXPECT_EQ(retry_busy([&] { return ++calls < 3 ? GP_ERROR_CAMERA_BUSY : GP_OK; }, 5, 1), GP_OK);
  EXPECT_EQ(calls, 3);
  calls = 0;
  EXPECT_EQ(retry_busy(
                [&] {
                  ++calls;
                  return GP_ERROR_CAMERA_BUSY;
                },
                4, 1),
            GP_ERROR_CAMERA_BUSY);
  EXPECT_EQ(calls, 4);
  calls = 0;
  EXPECT_EQ(retry_busy(
                [&] {
                  ++calls;
                  return GP_ERROR_IO;
                },
                4, 1),
            GP_ERROR_IO);  // other errors: no retry
  EXPECT_EQ(calls, 1);
}

TEST(Gphoto, CameraSpecs) {
  EXPECT_EQ(parse_gphoto_spec("gphoto2").model, "");
  const GphotoSpec s = parse_gphoto_spec("gphoto2:Directory Browse@disk:/tmp/a@b");
  EXPECT_EQ(s.model, "Directory Browse@disk:/tmp/a");  // the last @ splits: ports have none
  EXPECT_EQ(s.port, "b");
  EXPECT_THROW(parse_gphoto_spec("gphoto2:Canon"), std::exception);
}

TEST(Camera, ResponseNoiseAndSaturation) {
  Image l;
  l.width = 4, l.height = 1;
  l.rgb = {0, 0, 0, 0.001f, 0.001f, 0.001f, 0.02f, 0.02f, 0.02f, 10, 10, 10};
  CameraModel m;
  m.full_well = 0;  // no noise: the curve exactly
  const Image8 f = expose(l, 0.5, m, 7);
  EXPECT_EQ(f.rgb[0], 0);
  EXPECT_EQ(f.rgb[3], std::lround(255 * std::pow(40 * 0.001 * 0.5, 1 / 2.2)));
  EXPECT_EQ(f.rgb[6], std::lround(255 * std::pow(40 * 0.02 * 0.5, 1 / 2.2)));
  EXPECT_EQ(f.rgb[9], 255);  // saturated
  // with noise: deterministic per frame seed, different between frames, centred on the curve
  m.full_well = 20000;
  Image flat;
  flat.width = 100, flat.height = 100;
  flat.rgb.assign(30000, 0.005f);
  const Image8 a = expose(flat, 0.5, m, 1), b = expose(flat, 0.5, m, 1), c = expose(flat, 0.5, m, 2);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NE(a.rgb, c.rgb);
  double mean = 0;
  for (uint8_t v : a.rgb) mean += v / 30000.0;
  EXPECT_NEAR(mean, 255 * std::pow(0.1, 1 / 2.2),
              0.3);  // 2.2% noise per pixel, 30000 pixels: 0.02 codes; 0.3 covers the curve's bend
}

// A camera whose frames are one pixel of X = radiance * t, saturating at 255 above X = 1, and whose shortest shutter
// is `fastest_s` (shorter requests get that): what shoot_until_unclipped sees of a real one.
struct OnePixelCamera {
  double radiance, fastest_s;
  std::string dir;
  std::vector<double> asked;
  Shot operator()(const ShotRequest& r) {
    Shot s;
    for (size_t k = 0; k < r.exposures_s.size(); ++k) {
      asked.push_back(r.exposures_s[k]);
      const double t = std::max(r.exposures_s[k], fastest_s);
      Image8 f;
      f.width = f.height = 1;
      f.rgb.assign(3, static_cast<uint8_t>(std::min(255.0, std::round(255 * radiance * t))));
      const std::string file = dir + "/frame-" + std::to_string(r.first_frame + k) + ".png";
      write_png(file, f);
      s.frames.push_back({file, t, exposure_label(t)});
    }
    return s;
  }
};

TEST(Shoot, TheBracketGoesOnWhileTheShortestFrameSaturates) {
  const std::string dir = ::testing::TempDir() + "/unclipped";
  std::filesystem::create_directories(dir);
  ShotRequest req;
  req.exposures_s = {0.02, 0.08, 0.2, 1};
  // X = 14 at 20 ms: 5 ms gives 3.5 (still 255), 1.25 ms gives 0.875 (code 223): two frames added
  OnePixelCamera cam{700, 1e-4, dir, {}};
  std::vector<std::string> added;
  Shot s = shoot_until_unclipped(std::ref(cam), req, 0.25e-3, &added);
  ASSERT_EQ(s.frames.size(), 6u);
  EXPECT_DOUBLE_EQ(s.frames[4].exposure_s, 0.005);
  EXPECT_DOUBLE_EQ(s.frames[5].exposure_s, 0.00125);
  EXPECT_EQ(s.frames[5].file, dir + "/frame-5.png");
  EXPECT_EQ(added, (std::vector<std::string>{"1/200", "1/800"}));
  // nothing saturates: nothing added; the floor: 20 ms is the shortest allowed, nothing added either
  cam = OnePixelCamera{10, 1e-4, dir, {}};
  EXPECT_EQ(shoot_until_unclipped(std::ref(cam), req, 0.25e-3, nullptr).frames.size(), 4u);
  cam = OnePixelCamera{700, 1e-4, dir, {}};
  EXPECT_EQ(shoot_until_unclipped(std::ref(cam), req, 0.02, nullptr).frames.size(), 4u);
  // a camera whose fastest shutter is 1/1000 s: it stops there instead of asking for ever shorter ones
  cam = OnePixelCamera{1e6, 1e-3, dir, {}};
  s = shoot_until_unclipped(std::ref(cam), req, 1e-6, nullptr);
  EXPECT_DOUBLE_EQ(s.frames.back().exposure_s, 1e-3);
  EXPECT_EQ(s.frames.size(), 8u);  // 5 ms, 1.25 ms, then 1 ms (asked 0.3125 ms), then 1 ms again: the end
}

}  // namespace
}  // namespace rf
