// dmx-aim: point the rig at a light direction (paper section 5): the calibration's preferred head, its pan and
// tilt, the kernel's iris and frost, one DMX universe sent; waits until the head is still; writes aim.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/error.hpp"
#include "core/manifest.hpp"
#include "core/tool.hpp"
#include "rig/calibration.hpp"
#include "rig/rig_setup.hpp"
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
  tool.app.add_option("--state", state_path, "the rig's last state, read and rewritten (rf/rig-state/1)")->capture_default_str();
  tool.app.add_option("--dmx", dmx, "sim, sacn:HOST[:UNIVERSE] or artnet:HOST[:UNIVERSE]")->capture_default_str();
  tool.app.add_option("--set", set_path, "the direction comes from this set ...");
  tool.app.add_option("--id", id, "... with this id");
  tool.app.add_option("--theta-deg", theta_deg, "or the direction: angle from the zenith");
  tool.app.add_option("--phi-deg", phi_deg, "azimuth")->capture_default_str();
  tool.app.add_option("--kernel", kernel, "narrow, wide, or a kernel file with iris_percent and frost")->capture_default_str();
  tool.app.add_option("--head", head_name, "this head (rig-plan's choice) instead of the calibration's preferred one");
  tool.app.add_flag("--no-wait", no_wait, "send and return; do not wait for the head to settle");
  tool.app.add_option("-o,--output", out, "aim record (rf/aim/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    rf::Vec3 d;
    if (!set_path.empty()) {
      const rf::DirectionSet set = rf::read_set(set_path);
      size_t i = 0;
      while (i < set.ids.size() && set.ids[i] != id) ++i;
      if (i == set.ids.size()) throw rf::Error(set_path, "directions", "has no id " + std::to_string(id));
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
    int want = -1;
    if (!head_name.empty()) {
      while (++want < static_cast<int>(cal.heads.size()) && cal.heads[want] != head_name) {}
      if (want == static_cast<int>(cal.heads.size())) throw rf::Error(cal_path, "heads", "has no head \"" + head_name + "\"");
    }
    const rf::Aim a = want >= 0 ? rf::aim_with(cal, d, want) : rf::aim_for(cal, d);
    if (a.head < 0)
      throw rf::Error(cal_path, "", std::string(want >= 0 ? "head " + head_name + " does not reach" : "no head reaches") + " theta " + std::to_string(rf::theta_of(d) * 180 / M_PI) + ", phi " +
                                        std::to_string(rf::phi_of(d) * 180 / M_PI) + " degrees");
    size_t h = 0;
    while (h < rig.heads.size() && rig.heads[h].name != cal.heads[a.head]) ++h;
    if (h == rig.heads.size()) throw rf::Error(rig_path, "heads", "has no head \"" + cal.heads[a.head] + "\" (the calibration's)");
    rf::RigState state = rf::read_rig_state(state_path, rig);
    const rf::HeadState before = state.heads[h];
    rf::HeadState now;
    now.on = true, now.pan_deg = a.pan_deg, now.tilt_deg = a.tilt_deg;
    rf::kernel_dmx(kernel, &now.iris_percent, &now.frost);
    // the other heads keep their position (no needless travel) and go dark
    for (size_t k = 0; k < rig.heads.size(); ++k) {
      rf::HeadState s = k == h ? now : state.heads[k];
      if (k != h) s.on = false;
      rf::write_head(rig.heads[k].fixture, rig.heads[k].address, s, state.universe);
      state.heads[k] = rf::read_head(rig.heads[k].fixture, rig.heads[k].address, state.universe);
    }
    state.sequence = (state.sequence + 1) % 256;
    rf::send_dmx(target, state.universe, static_cast<uint8_t>(state.sequence));
    const double settle = rf::travel_s(rig.heads[h], before, state.heads[h]);  // as sent (16-bit steps)
    rf::write_rig_state(state_path, rig, state);
    if (!no_wait && target.kind != rf::DmxTarget::sim)
      std::this_thread::sleep_for(std::chrono::duration<double>(settle));
    // the brightness factor relative to the table's median: the image divided by it is the light of a typical spot
    std::vector<double> bs;
    for (const auto& smp : cal.samples)
      if (smp.lit) bs.push_back(smp.brightness);
    std::nth_element(bs.begin(), bs.begin() + bs.size() / 2, bs.end());
    const double factor = a.brightness / bs[bs.size() / 2];
    const rf::FixtureDef& f = rig.heads[h].fixture;
    rf::json channels = rf::json::array();
    for (int c = 0; c < f.channels; ++c)
      channels.push_back({{"channel", rig.heads[h].address + c}, {"value", state.universe[rig.heads[h].address - 1 + c]}});
    rf::json doc{{"schema", "rf/aim/1"}, {"theta_rad", rf::theta_of(d)}, {"phi_rad", rf::phi_of(d)}, {"kernel", kernel},
                 {"head", rig.heads[h].name}, {"pan_deg", state.heads[h].pan_deg}, {"tilt_deg", state.heads[h].tilt_deg},
                 {"iris_percent", now.iris_percent}, {"frost", now.frost}, {"brightness", factor},
                 {"settle_s", settle}, {"dmx", dmx}, {"sequence", state.sequence}, {"channels", channels}};
    if (id >= 0) doc["id"] = id;
    doc["producer"] = rf::producer(tool.name(), tool.args(), {rig_path, cal_path});
    rf::write_manifest(out, doc, "aim");
  });
}
