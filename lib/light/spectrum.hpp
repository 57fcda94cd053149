// The power spectrum of a light's intensity along phi (paper section 10.1, Fig. 14): the light centred at
// (theta, phi = 0), its intensity sampled at `samples` azimuths, a DFT, power |F(v)|^2 scaled so that
// power(0) = 1 ("the maximally transportable power"). v10 / v50: the first frequency (cycles per 360 degrees)
// whose power is below 10% / 50%; d = 360 deg / (2 v): the largest spacing of directions that still represents
// that frequency (the sampling theorem).
#pragma once
#include <vector>

#include "image/exr.hpp"
#include "light/kernel.hpp"
#include "light/target.hpp"

namespace rf {

struct Spectrum {
  std::vector<double> profile;  // intensity at phi_k = 2 pi k / samples
  std::vector<double> power;    // v = 0 .. samples / 2, power[0] = 1
  int v10 = 0, v50 = 0;         // 0: never drops below
  double d10_deg = 0, d50_deg = 0;
};

Spectrum spectrum_of(const std::vector<double>& profile);
// The kernel's profile along phi at polar angle theta (pi / 2: along the horizon, a great circle).
std::vector<double> kernel_profile(const Kernel& k, double theta_rad, int samples);

// A photographed light (an environment map or a calibration fish-eye image): its centre is the intensity-weighted
// mean direction of the texels above `threshold` x the brightest; the profile is the mean of the texels in each
// phi bin within half a bin (or half a texel) of the centre's theta, measured from the centre's phi. Empty bins are
// filled linearly from their neighbours.
struct MapProfile {
  std::vector<double> profile;
  double theta_rad = 0, phi_rad = 0;  // the light's centre
  int empty_bins = 0;
};
MapProfile map_profile(const Image& map, const MapLight& how, int samples, double threshold);

}  // namespace rf
