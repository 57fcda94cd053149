#include <gtest/gtest.h>
#include <gphoto2/gphoto2-result.h>

#include <cmath>

#include "rig/camera.hpp"
#include "rig/gphoto.hpp"
#include "rig/shoot.hpp"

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
  EXPECT_EQ(nearest_shutter(choices, 0.02), 5);   // exact
  EXPECT_EQ(nearest_shutter(choices, 0.0185), 5);  // 1/50 is nearer than 1/60 in log time
  EXPECT_EQ(nearest_shutter(choices, 0.018), 6);   // and here 1/60 is
  EXPECT_EQ(nearest_shutter(choices, 0.08), 4);   // 1/13 = 0.077
  EXPECT_EQ(nearest_shutter(choices, 1e-5), 7);
  EXPECT_EQ(nearest_shutter({"bulb", "auto"}, 0.02), -1);
}

TEST(Gphoto, ABusyCameraIsRetriedThenGivenUp) {
  int calls = 0;
  EXPECT_EQ(retry_busy([&] { return ++calls < 3 ? GP_ERROR_CAMERA_BUSY : GP_OK; }, 5, 1), GP_OK);
  EXPECT_EQ(calls, 3);
  calls = 0;
  EXPECT_EQ(retry_busy([&] { ++calls; return GP_ERROR_CAMERA_BUSY; }, 4, 1), GP_ERROR_CAMERA_BUSY);
  EXPECT_EQ(calls, 4);
  calls = 0;
  EXPECT_EQ(retry_busy([&] { ++calls; return GP_ERROR_IO; }, 4, 1), GP_ERROR_IO);  // other errors: no retry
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
  EXPECT_NEAR(camera_inverse(m, 64), std::pow(0.5, 2.2), 1e-15);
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
  EXPECT_NEAR(mean, 255 * std::pow(0.1, 1 / 2.2), 0.3);  // 2.2% noise per pixel, 30000 pixels: 0.02 codes; 0.3 covers the curve's bend
}

}  // namespace
}  // namespace rf
