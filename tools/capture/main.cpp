// capture: the capture step on a rig, real or virtual (paper section 5): every direction of a set without an image,
// in rig-plan's order, aimed over DMX, photographed as a bracket, merged; the capture manifest last.
#include <cmath>

#include "capture/capture.hpp"
#include "cli/analysis_options.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("capture",
                "Capture a direction set on the rig: aim, settle, bracket and merge each direction still missing.");
  rf::CaptureRequest req;
  std::vector<double> exposures_ms{20, 80, 200, 1000};
  double min_exposure_ms = 0.25;
  bool no_merge = false;
  tool.app.add_option("SET", req.set_path, "directions (rf/set/1)")->required();
  tool.app.add_option("--images", req.images, "folder of the merged images <id>.exr")->capture_default_str();
  tool.app.add_option("--shots", req.shots, "folder of the aims, brackets and frames <id>/")->capture_default_str();
  tool.app.add_option("-o,--output", req.record, "capture manifest (rf/capture/1), written last");
  tool.app.add_option("--plan", req.plan, "the order (rf/plan/1): read, or made for the missing directions and kept");
  tool.app.add_option("--rig", req.rig, "the heads (rf/rig/1)")->capture_default_str();
  bool no_rig = false;
  tool.app.add_flag("--no-rig", no_rig,
                    "no heads to aim: the camera lights each direction itself (sim: the set's "
                    "direction and kernel; the virtual rig's camera alone, CAMERA=hdr-sim)");
  tool.app.add_option("--calibration", req.calibration, "the calibration (rf/calibration/1)")->capture_default_str();
  tool.app.add_option("--state", req.state, "the rig's last state, read and rewritten (rf/rig-state/1)")
      ->capture_default_str();
  tool.app.add_option("--response", req.response, "the camera's response (rf/response/1)")->capture_default_str();
  tool.app.add_option("--lock", req.lock, "the rig's lock, held for the whole step")->capture_default_str();
  tool.app
      .add_option("--camera", req.camera,
                  "sim[:SCENE] (the virtual rig as DMX left it), exec:CMD or gphoto2[:MODEL@PORT]")
      ->capture_default_str();
  tool.app
      .add_option("--dmx", req.dmx,
                  "sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]")
      ->capture_default_str();
  tool.app
      .add_option("--keep-alive-s", req.keep_alive_s,
                  "sacn / artnet: resend the frame this often while the step "
                  "runs (receivers drop a source after 2.5 s of silence; 0: never)")
      ->check(rf::non_negative())
      ->capture_default_str();
  tool.app.add_option("--exposures-ms", exposures_ms, "the bracket")
      ->delimiter(',')
      ->check(rf::positive())
      ->capture_default_str();
  tool.app
      .add_option("--min-exposure-ms", min_exposure_ms,
                  "while the shortest frame still saturates somewhere, add one a "
                  "quarter as long, down to this")
      ->check(rf::positive())
      ->capture_default_str();
  tool.app.add_option("--width", req.width, "sim: pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  tool.app.add_option("--height", req.height, "sim: pixels")->check(CLI::Range(1, 16384))->capture_default_str();
  rf::add_analysis_cache_options(tool.app, req.analysis);
  tool.app.add_flag("--no-merge", no_merge, "only the brackets (for hdr-merge --calibrate); no images, no manifest");
  tool.app.add_flag("--dry-run", req.dry_run,
                    "plan, aim and wait for each direction and print it: no shutter, no files "
                    "but the rig state");
  return tool.run(argc, argv, [&] {
    req.merge = !no_merge;
    if (no_rig) req.rig.clear();
    req.exposures_s.clear();
    for (double ms : exposures_ms) req.exposures_s.push_back(ms / 1000);
    req.min_exposure_s = min_exposure_ms / 1000;
    rf::capture(req, tool.name(), tool.args());
  });
}
