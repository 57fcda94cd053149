// dmx-aim: point the rig at a light direction (paper section 5): the calibration's preferred head, its pan and
// tilt, the kernel's iris and frost, one DMX universe sent; waits until the head is still; writes aim.json.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "calib/aim.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("dmx-aim", "Aim the rig at a light direction: head, pan, tilt, iris and frost over DMX.");
  std::string rig_path = "rig.json", cal_path = "calibration.json", state_path = "rig-state.json", dmx = "sim",
              set_path, kernel = "narrow", out = "-", head_name;
  int id = -1;
  double theta_deg = -1, phi_deg = 0;
  bool no_wait = false;
  tool.app.add_option("--rig", rig_path, "the heads (rf/rig/1)")->capture_default_str();
  tool.app.add_option("--calibration", cal_path, "the calibration (rf/calibration/1)")->capture_default_str();
  tool.app.add_option("--state", state_path, "the rig's last state, read and rewritten (rf/rig-state/1)")
      ->capture_default_str();
  tool.app
      .add_option("--dmx", dmx,
                  "sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]")
      ->capture_default_str();
  tool.app.add_option("--set", set_path, "the direction comes from this set ...");
  tool.app.add_option("--id", id, "... with this id");
  tool.app.add_option("--theta-deg", theta_deg, "or the direction: angle from the zenith");
  tool.app.add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  tool.app.add_option("--kernel", kernel, "narrow, wide, or a kernel file with iris_percent and frost")
      ->capture_default_str();
  tool.app.add_option("--head", head_name, "this head (rig-plan's choice) instead of the calibration's preferred one");
  tool.app.add_flag("--no-wait", no_wait, "send and return; do not wait for the head to settle");
  tool.app.add_option("-o,--output", out, "aim record (rf/aim/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    rf::Vec3 d;
    if (!set_path.empty()) {
      const rf::DirectionSet set = rf::read_set(set_path);
      const size_t i = rf::index_of(set, id, set_path);
      d = set.dirs[i];
      if (!set.kernels[i].empty() && kernel == "narrow") kernel = set.kernels[i];
    } else if (theta_deg >= 0) {
      d = rf::dir_from_theta_phi(theta_deg * M_PI / 180, phi_deg * M_PI / 180);
    } else {
      throw rf::UsageError("", "give --set and --id, or --theta-deg");
    }
    const rf::DmxTarget target = rf::parse_dmx_target(dmx);
    const rf::Rig rig = rf::read_rig(rig_path);
    const rf::RigCalibration cal = rf::read_calibration(cal_path);
    rf::RigState state = rf::read_rig_state(state_path, rig);
    const rf::AimResult a = rf::aim_rig(rig, rig_path, cal, cal_path, state, d, kernel, head_name);
    rf::DmxLink link(target, static_cast<uint8_t>(state.sequence));
    link.send(state.universe);  // the state is written only once the frame is out
    state.sequence = link.sequence();
    rf::write_rig_state(state_path, rig, state);
    // a network receiver keeps the frame only while it is resent: the link does so during the wait
    if (!no_wait && target.kind != rf::DmxTarget::sim)
      std::this_thread::sleep_for(std::chrono::duration<double>(a.settle_s));
    link.check();
    rf::json doc = a.record;
    doc["dmx"] = dmx, doc["sequence"] = state.sequence;
    if (id >= 0) doc["id"] = id;
    doc["producer"] = rf::producer(tool.name(), tool.args(), {rig_path, cal_path});
    rf::write_manifest(out, doc, "aim");
  });
}
