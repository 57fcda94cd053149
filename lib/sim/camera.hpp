// The virtual rig's camera (paper section 5.1): linear radiance -> exposure X = gain * L * t -> photon and read
// noise -> a response curve -> 8-bit codes that saturate at 255. Deterministic: the noise of a pixel depends only
// on the seed, the frame's seed and the pixel.
#pragma once
#include <cstdint>

#include "image/exr.hpp"
#include "image/png.hpp"

namespace rf {

struct CameraModel {
  double gain = 40;          // X per unit radiance and second; X = 1 is white (most highlights of the virtual
                             // scenes saturate above 20 ms; the bottle's rim in grazing light, 18x, below 1.4 ms)
  double gamma = 2.2;        // response: code = 255 * X^(1 / gamma)
  double full_well = 20000;  // photo-electrons at X = 1: shot noise sigma = sqrt(X / full_well); 0: no noise
  double read_noise = 4;     // electrons
  uint64_t seed = 1;
};

Image8 expose(const Image& radiance, double exposure_s, const CameraModel& m, uint64_t frame_seed);

}  // namespace rf
