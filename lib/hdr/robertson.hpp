// HDR merging and response recovery after Robertson, Borman and Stevenson (2003), as the paper used through
// pfstools: x = sum_i w(z_i) t_i f^-1(z_i) / sum_i w(z_i) t_i^2 per pixel and channel, on exact 8-bit codes.
#pragma once
#include <array>
#include <vector>

#include "image/exr.hpp"
#include "image/png.hpp"

namespace rf {

constexpr int kCodes = 256;

// Robertson's weight, the shape OpenCV uses: a Gaussian bump over the codes, 1 at mid-grey and exactly 0 at 0 and
// 255 (codes there carry no measurement: under-exposed or saturated).
double robertson_weight(int z);

// f^-1 per channel: the exposure (irradiance x time) that gives code z, normalised so that f^-1(128) = 1.
struct Response {
  std::array<std::array<double, kCodes>, 3> inv;
};
Response linear_response();  // f^-1(z) = z / 128

struct Frame {
  const Image8* codes;  // exact 8-bit codes
  double exposure_s;
};

struct MergeStats {
  long pixels = 0;
  long saturated = 0;     // pixels saturated (code 255) in every frame in some channel: the shortest exposure used
  long underexposed = 0;  // pixels at code 0 in every frame in some channel: the longest exposure used
};

// Frames must share one size. A pixel without a single usable code falls back to the shortest exposure (when it
// saturates) or the longest (when it is black) and is counted, never silently set to 0 as OpenCV does.
Image merge_robertson(const std::vector<Frame>& frames, const Response& r, MergeStats* stats);

// Linear frames (16-bit PNG, OpenEXR): the same estimator with f^-1 the identity; the weight is 1 inside the
// usable range and 0 at black and at `saturation` (within 0.5%), where a frame measures nothing. The same
// fallbacks and counts as merge_robertson. saturation = infinity: nothing clips (a renderer's EXR frames).
struct LinearFrame {
  const Image* values;
  double exposure_s;
  double saturation;
};
Image merge_linear(const std::vector<LinearFrame>& frames, MergeStats* stats);

struct Calibration {
  Response response;
  int iterations = 0;
  double change = 0;  // largest change of f^-1 over the codes that occur, in the last iteration
  bool converged = false;
  double smoothness = 0;                     // the prior's weight it was recovered with
  std::array<int, 3> codes_seen{{0, 0, 0}};  // per channel, codes that occur in the frames
};

// Robertson's response: the f^-1 at which his update (f^-1(m) = the mean of t_i x_j over the pixels with code m,
// normalised at mid-grey, alternating with the merge) stops changing. Iterating from a linear start converges very
// slowly (it is the power method for the update's dominant eigenvector: on a gamma-2.2 camera f^-1(64) still moves
// after 3000 iterations, ours and OpenCV's alike; OpenCV stops after 30), so the fixed point is solved for directly
// (a 256 x 256 eigenproblem), then Robertson's update runs until it changes
// f^-1 by less than `tol` (relative to f^-1(128) = 1): the convergence test. Codes that never occur get no
// estimate (OpenCV then returns NaN and runs all its iterations): they are interpolated between the codes that
// do, and the curve is kept monotone (pool-adjacent-violators weighted by the pixel counts).
// smoothness > 0: each update is replaced by the curve nearest it in the pixel counts' weights plus `smoothness`
// times its squared second differences (codes 1..254); unseen codes then take their values from their neighbours.
// A fixed prior, so its pull fades as the data grow; without it one small noisy bracket's fixed point fits the
// noise code by code (1.9% off the true curve against 0.26%, robertson_test).
constexpr double kDefaultSmoothness = 3e4;
Calibration calibrate_robertson(const std::vector<std::vector<Frame>>& brackets, int max_iterations = 100,
                                double tol = 1e-3, double smoothness = kDefaultSmoothness);

}  // namespace rf
