#include "calib/aim.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rf {

AimResult aim_rig(const Rig& rig, const std::string& rig_path, const RigCalibration& cal, const std::string& cal_path,
                  RigState& state, const Vec3& d, const std::string& kernel, const std::string& head_name) {
  int want = -1;
  if (!head_name.empty()) {
    while (++want < static_cast<int>(cal.heads.size()) && cal.heads[want] != head_name) {
    }
    if (want == static_cast<int>(cal.heads.size())) throw Error(cal_path, "heads", "has no head \"" + head_name + "\"");
  }
  const Aim a = want >= 0 ? aim_with(cal, d, want) : aim_for(cal, d);
  if (a.head < 0)
    throw Error(cal_path, "",
                std::string(want >= 0 ? "head " + head_name + " does not reach" : "no head reaches") + " theta " +
                    std::to_string(theta_of(d) * 180 / M_PI) + ", phi " + std::to_string(phi_of(d) * 180 / M_PI) +
                    " degrees");
  size_t h = 0;
  while (h < rig.heads.size() && rig.heads[h].name != cal.heads[a.head]) ++h;
  if (h == rig.heads.size())
    throw Error(rig_path, "heads", "has no head \"" + cal.heads[a.head] + "\" (the calibration's)");
  AimResult r;
  r.head = static_cast<int>(h);
  r.settle_s = aim_head_at(rig, state, r.head, a.pan_deg, a.tilt_deg, kernel);
  // the brightness factor relative to the table's median: the image divided by it is the light of a typical spot
  std::vector<double> bs;
  for (const auto& smp : cal.samples)
    if (smp.lit) bs.push_back(smp.brightness);
  if (bs.empty()) throw Error(cal_path, "samples", "has no lit sample: the calibration saw no spot");
  std::nth_element(bs.begin(), bs.begin() + bs.size() / 2, bs.end());
  r.brightness = a.brightness / bs[bs.size() / 2];
  const RigHead& rh = rig.heads[h];
  json channels = json::array();
  for (int c = 0; c < rh.fixture.channels; ++c)
    channels.push_back({{"channel", rh.address + c}, {"value", state.universe[rh.address - 1 + c]}});
  r.record = {{"schema", "rf/aim/1"},
              {"theta_rad", theta_of(d)},
              {"phi_rad", phi_of(d)},
              {"kernel", kernel},
              {"head", rh.name},
              {"pan_deg", state.heads[h].pan_deg},
              {"tilt_deg", state.heads[h].tilt_deg},
              {"iris_percent", state.heads[h].iris_percent},
              {"frost", state.heads[h].frost},
              {"brightness", r.brightness},
              {"settle_s", r.settle_s},
              {"channels", channels}};
  return r;
}

double aim_head_at(const Rig& rig, RigState& state, int head, double pan_deg, double tilt_deg,
                   const std::string& kernel) {
  const HeadState before = state.heads[head];
  HeadState now;
  now.on = true, now.pan_deg = pan_deg, now.tilt_deg = tilt_deg;
  kernel_dmx(kernel, &now.iris_percent, &now.frost);
  // the other heads keep their position (no needless travel) and go dark
  for (size_t k = 0; k < rig.heads.size(); ++k) {
    HeadState s = static_cast<int>(k) == head ? now : state.heads[k];
    if (static_cast<int>(k) != head) s.on = false;
    write_head(rig.heads[k].fixture, rig.heads[k].address, s, state.universe);
    state.heads[k] = read_head(rig.heads[k].fixture, rig.heads[k].address, state.universe);
  }
  return travel_s(rig.heads[head], before, state.heads[head]);  // as sent (16-bit steps)
}

double worst_travel_s(const Rig& rig) {
  double worst = 0;
  for (const auto& h : rig.heads)
    worst = std::max(
        worst,
        std::max(h.fixture.pan_max_deg / h.pan_speed_deg_s, h.fixture.tilt_max_deg / h.tilt_speed_deg_s) + h.settle_s);
  return worst;
}

}  // namespace rf
