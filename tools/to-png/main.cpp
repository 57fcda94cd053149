// to-png: a linear EXR as an 8-bit sRGB PNG for looking at it (reports, the viewer's tests).
#include <cstdio>

#include "core/error.hpp"
#include "core/tool.hpp"
#include "image/png.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("to-png", "Tone-map a linear OpenEXR image to an 8-bit sRGB PNG: x 2^stops, clamp, sRGB curve.");
  std::string in, out;
  double stops = 0, percentile = -1;
  tool.app.add_option("INPUT", in, "linear image (OpenEXR)")->required();
  tool.app.add_option("-o,--output", out, "PNG to write")->required();
  auto* g_stops = tool.app.add_option("--exposure", stops, "exposure in stops (x 2^stops)")->capture_default_str();
  tool.app.add_option("--auto", percentile, "choose the exposure that maps this percentile of the pixels to white")
      ->check(CLI::Range(0.0, 100.0))->excludes(g_stops);
  return tool.run(argc, argv, [&] {
    rf::Image img = rf::read_exr(in);
    rf::check_finite(img, in);
    if (percentile >= 0) stops = rf::auto_exposure(img, percentile);
    rf::write_png(out, rf::tonemap_srgb8(img, stops));
    std::printf("%.6g\n", stops);  // the exposure used, so a caller can tone-map others alike
  });
}
