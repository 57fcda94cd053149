// to-png: a linear EXR as an 8-bit sRGB PNG for looking at it (reports, the viewer's tests).
#include <cmath>
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "image/png.hpp"
#include "image/tiff.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("to-png", "Tone-map a linear OpenEXR image to an 8-bit sRGB PNG: x 2^stops, clamp, sRGB curve.");
  std::string in, out;
  double stops = 0, percentile = -1;
  bool linear16 = false;
  tool.app.add_option("INPUT", in, "linear image (OpenEXR)")->required();
  tool.app.add_option("-o,--output", out, "PNG to write")->required();
  auto* g_stops = tool.app.add_option("--exposure", stops, "exposure in stops (x 2^stops)")->capture_default_str();
  tool.app.add_flag(
      "--linear16", linear16,
      "write 16 bits, linear (no curve): a camera's linear frame, 0-1 -> 0-65535 (PNG, or TIFF for -o x.tif)");
  tool.app.add_option("--auto", percentile, "choose the exposure that maps this percentile of the pixels to white")
      ->check(CLI::Range(0.0, 100.0))
      ->excludes(g_stops);
  return tool.run(argc, argv, [&] {
    rf::Image img = rf::read_exr(in);
    rf::check_finite(img, in);
    if (percentile >= 0) stops = rf::auto_exposure(img, percentile);
    if (linear16) {
      const float k = static_cast<float>(std::exp2(stops));
      for (float& v : img.rgb) v *= k;
      const bool tiff =
          out.size() > 4 && (out.substr(out.size() - 4) == ".tif" || out.substr(out.size() - 5) == ".tiff");
      if (tiff)
        rf::write_tiff16_linear(out, img);
      else
        rf::write_png16_linear(out, img);
    } else {
      rf::write_png(out, rf::tonemap_srgb8(img, stops));
    }
    std::printf("%.6g\n", stops);  // the exposure used, so a caller can tone-map others alike
  });
}
