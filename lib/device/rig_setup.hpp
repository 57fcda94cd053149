// The rig as files: rig.json (rf/rig/1: the heads, their fixture definitions, DMX addresses and speeds) and
// rig-state.json (rf/rig-state/1: what the rig was last told: the universe, each head's state, the DMX sequence
// number). dmx-aim reads and writes the state; the virtual rig's camera reads it to know the light.
#pragma once
#include <string>
#include <vector>

#include "device/dmx.hpp"
#include "device/fixture.hpp"

namespace rf {

struct RigHead {
  std::string name;
  FixtureDef fixture;
  int address = 1;
  double pan_speed_deg_s = 150, tilt_speed_deg_s = 150, settle_s = 0.3;
};

struct Rig {
  std::vector<RigHead> heads;
};
// Fixture paths in rig.json are relative to rig.json's folder; "pan_max_deg" / "tilt_max_deg" override the
// definition's (QLC+'s Varyscan P3 file says 450 in its 22-channel mode, the paper 430).
Rig read_rig(const std::string& path);

struct RigState {
  Universe universe{};
  std::vector<HeadState> heads;  // as the rig's heads
  int sequence = 0;
};
// A missing file is a rig just switched on: every head at pan 0, tilt 0, off.
RigState read_rig_state(const std::string& path, const Rig& rig);
void write_rig_state(const std::string& path, const Rig& rig, const RigState& s);

// The DMX settings of a kernel: narrow = iris 30%, no frost; wide = iris open, frost (section 5); a kernel file
// (rf/kernel/1) gives its own "iris_percent" and "frost".
void kernel_dmx(const std::string& kernel, double* iris_percent, bool* frost);

// Seconds until a head that moves from `from` to `to` is still again: the slower axis's travel plus the settle.
double travel_s(const RigHead& h, const HeadState& from, const HeadState& to);

}  // namespace rf
