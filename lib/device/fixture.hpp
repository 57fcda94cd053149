// Fixture definitions as data, in the two formats lighting people use: QLC+ .qxf (XML) and the Open Fixture
// Library's JSON. Only what aiming a moving head needs is kept: where pan, tilt (and their fine channels), shutter,
// dimmer, iris and frost sit in the mode, their ranges, and the pan and tilt ranges in degrees.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rf {

struct FixtureDef {
  std::string model, mode, file;
  int channels = 0;  // in the mode
  // offsets in the mode (0-based), -1 when the fixture has none
  int pan = -1, pan_fine = -1, tilt = -1, tilt_fine = -1, shutter = -1, dimmer = -1, iris = -1, frost = -1;
  double pan_max_deg = 0, tilt_max_deg = 0;
  int shutter_open = 255, shutter_closed = 0;
  int iris_closed = 0, iris_open = 255;  // the DMX values of 0% and 100% of the iris's continuous range
  int frost_on = -1, frost_off = 0;      // the frost slot (its middle) and the open slot on the frost's channel
};

// .qxf or .json by the file's name; `mode` "" = the mode with the most channels.
FixtureDef load_fixture(const std::string& path, const std::string& mode = "");

// What a head is asked to do.
struct HeadState {
  bool on = false;
  double pan_deg = 0, tilt_deg = 0;
  double iris_percent = 100;
  bool frost = false;
};

// The head's channels in a universe of 512 (address 1-based): 16-bit pan and tilt when there are fine channels.
void write_head(const FixtureDef& f, int address, const HeadState& s, std::array<uint8_t, 512>& universe);
// And back (the virtual rig's receiver).
HeadState read_head(const FixtureDef& f, int address, const std::array<uint8_t, 512>& universe);

}  // namespace rf
