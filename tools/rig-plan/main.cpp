// rig-plan: the order of a capture and the rig time it costs, as given and ordered to shorten the heads' travel.
// --by-iteration plans each iteration's new directions on its own, in turn, as an adaptive session takes them.
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/tool.hpp"
#include "rig/plan.hpp"
#include "sphere/direction_set.hpp"

namespace {
rf::json cost_json(const rf::PlanCost& c) {
  return {{"move_s", c.move_s}, {"exposure_s", c.exposure_s}, {"download_s", c.download_s}, {"total_s", c.total()}};
}
void add(rf::PlanCost& a, const rf::PlanCost& b) { a.move_s += b.move_s, a.exposure_s += b.exposure_s, a.download_s += b.download_s; }
}  // namespace

int main(int argc, char** argv) {
  rf::Tool tool("rig-plan", "Order a capture to shorten the heads' travel; estimate the rig time, as given and ordered.");
  std::string set_path, rig_path = "rig.json", cal_path = "calibration.json", state_path, out = "-", missing;
  std::vector<double> exposures_ms{20, 80, 200, 1000};
  rf::CaptureTimes times;
  bool by_iteration = false;
  int only = -1;
  tool.app.add_option("SET", set_path, "directions (rf/set/1)")->required();
  tool.app.add_option("--rig", rig_path, "the heads (rf/rig/1)")->capture_default_str();
  tool.app.add_option("--calibration", cal_path, "the calibration (rf/calibration/1)")->capture_default_str();
  tool.app.add_option("--state", state_path, "where the heads start (rf/rig-state/1; default: pan 0, tilt 0)");
  tool.app.add_option("--iteration", only, "only the directions this iteration inserted (a capture step's)");
  tool.app.add_option("--missing", missing, "only the directions without an image <folder>/<id>.exr yet (a capture step's)");
  tool.app.add_flag("--by-iteration", by_iteration, "each iteration's directions in turn (a whole adaptive session)");
  tool.app.add_option("--exposures-ms", exposures_ms, "the bracket")->delimiter(',')->capture_default_str();
  tool.app.add_option("--download-s", times.download_s, "per bracket: downloads and camera overhead")->capture_default_str();
  tool.app.add_option("-o,--output", out, "plan (rf/plan/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    times.exposure_s = 0;
    for (double ms : exposures_ms) times.exposure_s += ms / 1000;
    const rf::DirectionSet set = rf::read_set(set_path);
    const rf::Rig rig = rf::read_rig(rig_path);
    const rf::RigCalibration cal = rf::read_calibration(cal_path);
    rf::RigState state = rf::read_rig_state(state_path, rig);
    // groups of directions captured together, in the order they are captured
    std::map<int, std::vector<size_t>> groups;
    for (size_t i = 0; i < set.ids.size(); ++i) {
      const int it = by_iteration ? set.inserted[i] : 0;
      if ((only < 0 || set.inserted[i] == only) && (missing.empty() || !rf::file_exists(missing + "/" + std::to_string(set.ids[i]) + ".exr")))
        groups[it].push_back(i);
    }
    if (groups.empty() && !missing.empty()) groups[0];  // every image there: nothing to plan
    if (groups.empty()) throw rf::Error(set_path, "directions", "has none of iteration " + std::to_string(only));
    rf::RigState given_state = state;
    rf::PlanCost given, ordered;
    rf::json shots = rf::json::array();
    for (const auto& [group, idx] : groups) {
      std::vector<rf::Vec3> dirs;
      for (size_t i : idx) dirs.push_back(set.dirs[i]);
      const auto g = rf::with_file(set_path, [&] { return rf::plan_as_given(cal, rig, dirs, given_state); });
      const auto o = rf::with_file(set_path, [&] { return rf::plan_ordered(cal, rig, dirs, state); });
      add(given, rf::plan_cost(g, times)), add(ordered, rf::plan_cost(o, times));
      for (const auto& s : g) given_state.heads[s.head].pan_deg = s.pan_deg, given_state.heads[s.head].tilt_deg = s.tilt_deg;
      for (const auto& s : o) {
        state.heads[s.head].pan_deg = s.pan_deg, state.heads[s.head].tilt_deg = s.tilt_deg;
        shots.push_back({{"id", set.ids[idx[s.index]]}, {"iteration", set.inserted[idx[s.index]]}, {"head", rig.heads[s.head].name},
                         {"pan_deg", s.pan_deg}, {"tilt_deg", s.tilt_deg}, {"move_s", s.move_s}});
      }
    }
    rf::json doc{{"schema", "rf/plan/1"}, {"set", set_path}, {"groups", groups.size()}, {"shots", shots},
                 {"as_given", cost_json(given)}, {"ordered", cost_json(ordered)},
                 {"per_bracket", {{"exposure_s", times.exposure_s}, {"download_s", times.download_s}}}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {set_path, rig_path, cal_path});
    rf::write_manifest(out, doc, "plan");
  });
}
