// hdr-merge: a bracket of 8-bit frames as one linear HDR image (Robertson, Borman and Stevenson 2003, as the paper
// used through pfstools); --calibrate: the camera response from a set of brackets.
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "hdr/bracket.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("hdr-merge", "Merge a bracket into a linear OpenEXR (Robertson); --calibrate: recover the response.");
  std::vector<std::string> in;
  std::string response_path, out;
  bool calibrate = false;
  int max_iterations = 100;
  double tolerance = 1e-3, scale = 1, smoothness = rf::kDefaultSmoothness;
  tool.app.add_option("BRACKET", in, "bracket manifests (rf/bracket/1); one to merge, any number to --calibrate")
      ->required();
  tool.app.add_option("--response", response_path, "camera response (rf/response/1; default: a linear camera)");
  tool.app.add_flag("--calibrate", calibrate, "recover the response from the brackets and write it (rf/response/1)");
  tool.app.add_option("--max-iterations", max_iterations, "--calibrate: Robertson updates at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  tool.app
      .add_option("--tolerance", tolerance,
                  "--calibrate: converged when an update changes the response by "
                  "less than this (f^-1(128) = 1)")
      ->check(rf::positive())
      ->capture_default_str();
  tool.app
      .add_option("--smoothness", smoothness,
                  "--calibrate: weight of the response's squared second "
                  "differences, in pixels (0: Robertson's update alone)")
      ->check(rf::non_negative())
      ->capture_default_str();
  tool.app.add_option("--scale", scale, "divide the merged image by this (the calibration's brightness factor)")
      ->check(rf::positive())
      ->capture_default_str();
  tool.app.add_option("-o,--output", out, "merged image (OpenEXR), or with --calibrate the response (- = stdout)")
      ->required();
  return tool.run(argc, argv, [&] {
    std::vector<rf::Bracket> brackets;
    for (const auto& p : in) brackets.push_back(rf::read_bracket(p));
    if (!calibrate) {
      if (in.size() != 1) throw rf::UsageError("", "merge one bracket at a time (several are for --calibrate)");
      const rf::Response r = response_path.empty() ? rf::linear_response() : rf::read_response(response_path);
      rf::MergeStats st;
      const rf::Image img = rf::merge_bracket(in[0], brackets[0], r, scale, &st);
      rf::write_exr(out, img, rf::PixelFormat::float32);  // notes only after the output is there: a failure is one line
      if (st.saturated || st.underexposed)
        std::fprintf(stderr,
                     "hdr-merge: %s: %ld pixels saturated in every frame (the shortest exposure used), %ld black in "
                     "every frame (the longest used), of %ld\n",
                     in[0].c_str(), st.saturated, st.underexposed, st.pixels);
      return;
    }
    if (!brackets[0].frames.empty() && rf::is_linear_frame(brackets[0].frames[0].file))
      throw rf::Error(in[0], "frames", "are linear (16-bit or OpenEXR): they need no response");
    // every frame's codes, kept for the merge (and for every bracket when calibrating)
    std::vector<std::vector<rf::Image8>> codes(brackets.size());
    std::vector<std::vector<rf::Frame>> frames(brackets.size());
    std::vector<double> all_exposures;
    for (size_t b = 0; b < brackets.size(); ++b) {
      for (const auto& f : brackets[b].frames) codes[b].push_back(rf::read_frame(f.file));
      for (size_t i = 0; i < codes[b].size(); ++i) {
        if (codes[b][i].width != codes[b][0].width || codes[b][i].height != codes[b][0].height)
          throw rf::Error(brackets[b].frames[i].file, "", "is not the size of the bracket's first frame");
        frames[b].push_back({&codes[b][i], brackets[b].frames[i].exposure_s});
      }
      if (b == 0)
        for (const auto& f : brackets[b].frames) all_exposures.push_back(f.exposure_s);
    }
    const rf::Calibration cal =
        rf::with_file(in[0], [&] { return rf::calibrate_robertson(frames, max_iterations, tolerance, smoothness); });
    rf::json doc = rf::response_to_json(cal, static_cast<int>(brackets.size()));
    doc["exposure_ratios_equal"] = rf::equal_ratios(all_exposures);
    doc["producer"] = rf::producer(tool.name(), tool.args(), in);
    rf::write_manifest(out, doc, "response");
    if (doc["exposure_ratios_equal"])
      std::fprintf(stderr,
                   "hdr-merge: %s: the exposures step by one ratio: the response is only weakly determined "
                   "(take unequal steps, such as 20, 80, 200, 1000 ms)\n",
                   in[0].c_str());
    if (!cal.converged)
      std::fprintf(stderr, "hdr-merge: %s: not converged after %d updates (last change %.2g)\n", in[0].c_str(),
                   cal.iterations, cal.change);
  });
}
