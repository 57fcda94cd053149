// rig-plan: the order of a capture and the rig time it costs, as given and ordered to shorten the heads' travel.
// --by-iteration plans each iteration's new directions on its own, in turn, as an adaptive session takes them.
#include <cstdio>

#include "capture/plan.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("rig-plan",
                "Order a capture to shorten the heads' travel; estimate the rig time, as given and ordered.");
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
  tool.app.add_option("--missing", missing,
                      "only the directions without an image <folder>/<id>.exr yet (a capture step's)");
  tool.app.add_flag("--by-iteration", by_iteration, "each iteration's directions in turn (a whole adaptive session)");
  tool.app.add_option("--exposures-ms", exposures_ms, "the bracket")->delimiter(',')->capture_default_str();
  tool.app.add_option("--download-s", times.download_s, "per bracket: downloads and camera overhead")
      ->capture_default_str();
  tool.app.add_option("-o,--output", out, "plan (rf/plan/1), - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    times.exposure_s = 0;
    for (double ms : exposures_ms) times.exposure_s += ms / 1000;
    const rf::DirectionSet set = rf::read_set(set_path);
    const rf::Rig rig = rf::read_rig(rig_path);
    const rf::RigCalibration cal = rf::read_calibration(cal_path);
    const rf::RigState state = rf::read_rig_state(state_path, rig);
    rf::PlanScope scope;
    scope.only_iteration = only, scope.missing = missing, scope.by_iteration = by_iteration;
    rf::json doc = rf::plan_document(set, set_path, cal, rig, state, scope, times);
    doc["producer"] = rf::producer(tool.name(), tool.args(), {set_path, rig_path, cal_path});
    rf::write_manifest(out, doc, "plan");
  });
}
