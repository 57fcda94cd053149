// Brackets (rf/bracket/1: what hdr-shoot took) and camera responses (rf/response/1: what hdr-merge --calibrate
// recovered), and reading a frame's exact 8-bit codes (PNG or JPEG).
#pragma once
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "hdr/robertson.hpp"

namespace rf {

struct BracketFrame {
  std::string file;  // relative to the folder the tools run in (the session)
  double exposure_s;
  std::string label;  // the camera's own name for the exposure ("1/50"), when it has one
};

struct Bracket {
  std::vector<BracketFrame> frames;
  json doc;  // the whole manifest (direction, kernel, camera: carried into the merged image)
};

Bracket read_bracket(const std::string& path);
// A bracket already taken: its manifest is valid and every frame it lists is there.
bool bracket_complete(const std::string& path);
// The frame's 8-bit codes: .png or .jpg/.jpeg by the file's name.
Image8 read_frame(const std::string& path);
// Linear frames: a 16-bit PNG or TIFF (values 0-1, saturating at 1) or an OpenEXR (nothing saturates).
bool is_linear_frame(const std::string& path);
Image read_linear_frame(const std::string& path, double* saturation);

// One bracket as one linear image: 8-bit frames through the response (Robertson), linear frames (16-bit PNG, TIFF,
// OpenEXR) with none; divided by `scale` (the calibration's brightness factor); the bracket's direction, kernel and
// camera, its path, and the counts of clipped pixels go into the image's attributes. Frames of another size than
// the first, or 8-bit among linear ones, are an error naming the frame.
Image merge_bracket(const std::string& path, const Bracket& b, const Response& r, double scale, MergeStats* stats);

json response_to_json(const Calibration& cal, int brackets);
Response read_response(const std::string& path);

// True when every ratio between consecutive sorted exposures is the same (within 1%): then the response is only
// weakly determined (any warp periodic in log exposure with that ratio's period fits equally well).
bool equal_ratios(std::vector<double> exposures_s);

}  // namespace rf
