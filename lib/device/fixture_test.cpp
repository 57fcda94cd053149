#include "device/fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"

namespace rf {
namespace {

const std::string kData = RF_SOURCE_DIR "/tests/data/fixtures/";

TEST(Fixture, QlcAndOflReadTheSameVaryscanP3) {
  const FixtureDef q = load_fixture(kData + "JB-Lighting-Varyscan-P3.qxf");
  const FixtureDef o = load_fixture(kData + "jb-lighting-varyscan-p3.json");
  for (const FixtureDef* f : {&q, &o}) {
    SCOPED_TRACE(f->file);
    EXPECT_EQ(f->mode, "22 Channel");
    EXPECT_EQ(f->channels, 22);
    // the paper's fixture: pan, tilt, pan fine, tilt fine on 1-4; shutter 6; dimmer 7; iris 8; frost on 15
    EXPECT_EQ(f->pan, 0);
    EXPECT_EQ(f->tilt, 1);
    EXPECT_EQ(f->pan_fine, 2);
    EXPECT_EQ(f->tilt_fine, 3);
    EXPECT_EQ(f->shutter, 5);
    EXPECT_EQ(f->dimmer, 6);
    EXPECT_EQ(f->iris, 7);
    EXPECT_EQ(f->frost, 14);
    EXPECT_EQ(f->iris_closed, 0);
    EXPECT_EQ(f->iris_open, 126);
    EXPECT_EQ(f->frost_on, 103);  // the middle of the frost slot 80-127
    EXPECT_EQ(f->frost_off, 0);
    EXPECT_EQ(f->shutter_open, 16);
    EXPECT_EQ(f->shutter_closed, 0);
    EXPECT_EQ(f->tilt_max_deg, 270);
  }
  EXPECT_EQ(q.pan_max_deg, 450);  // the QLC+ file's 22-channel mode says 450 (its fixture-wide figure, 430)
  EXPECT_EQ(o.pan_max_deg, 430);  // the paper's
}

TEST(Fixture, A16BitUniverseRoundTrips) {
  const FixtureDef f = load_fixture(kData + "jb-lighting-varyscan-p3.json");
  std::array<uint8_t, 512> u{};
  HeadState s;
  s.on = true, s.pan_deg = 123.456, s.tilt_deg = 201.5, s.iris_percent = 30, s.frost = true;
  write_head(f, 101, s, u);
  // pan = round(123.456 / 430 * 65535) = 18816 = 0x4980: coarse on channel 101, fine on 103
  EXPECT_EQ(std::lround(123.456 / 430 * 65535), 0x4980);
  EXPECT_EQ(u[100], 0x49);
  EXPECT_EQ(u[102], 0x80);
  EXPECT_EQ(u[105], 16);   // shutter open
  EXPECT_EQ(u[106], 255);  // dimmer
  EXPECT_EQ(u[107], 38);   // iris 30% of 0-126
  EXPECT_EQ(u[114], 103);  // frost
  EXPECT_EQ(u[99], 0);     // nothing before the address
  const HeadState r = read_head(f, 101, u);
  EXPECT_TRUE(r.on);
  EXPECT_NEAR(r.pan_deg, s.pan_deg, 430.0 / 65535 / 2 + 1e-12);
  EXPECT_NEAR(r.tilt_deg, s.tilt_deg, 270.0 / 65535 / 2 + 1e-12);
  EXPECT_NEAR(r.iris_percent, 30, 100.0 / 126 / 2);
  EXPECT_TRUE(r.frost);
  EXPECT_THROW(write_head(f, 500, s, u), Error);  // 22 channels do not fit from 500
}

TEST(Fixture, BadDefinitionsAreErrorsNamingTheFile) {
  const std::string bad = testing::TempDir() + "/bad.qxf";
  std::ofstream(bad) << "<FixtureDefinition><Model>x</Model></Fixture";
  try {
    load_fixture(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.qxf"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_fixture(kData + "JB-Lighting-Varyscan-P3.qxf", "7 Channel"), Error);
  EXPECT_THROW(load_fixture(kData + "nope.json"), Error);
}

}  // namespace
}  // namespace rf
