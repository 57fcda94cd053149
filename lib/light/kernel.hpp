// Light kernels: the angular profile of an extended light (paper section 5.1, Fig. 2), as data.
#pragma once
#include <string>
#include <vector>

#include "sphere/direction.hpp"

namespace rf {

struct Kernel {
  std::string name;
  // Piecewise-linear radial profile: intensity at angle radius_rad[k] from the centre; zero beyond the last.
  std::vector<double> radius_rad, intensity;
  double support_rad() const { return radius_rad.back(); }
  double eval(double delta_rad) const;
  // Integral of the profile over the sphere, 2 pi * int K(d) sin d dd (steradians): the source power.
  double power() const;
};

// "narrow": iris 30%, no frost: an ~8 degree cone (flat to 3 degrees from the centre, zero at 4.5), steep edge.
// "wide": iris open with frost: raised cosine to 9 degrees (18 degrees across, half power at 4.5), smooth.
Kernel builtin_kernel(const std::string& name);
// A built-in name, or a kernel file (rf/kernel/1, a path ending in .json).
Kernel load_kernel(const std::string& name_or_file);

struct KernelSample {
  Vec3 dir;
  double weight;  // weights sum to 1: unit source power
};
// Deterministic quadrature of the kernel centred on `centre`: `rings` rings of equal angular width, ~6 samples per
// ring step, each ring turned by the golden angle. Weight = profile x ring solid angle / samples in the ring.
std::vector<KernelSample> sample_kernel(const Kernel& k, const Vec3& centre, int rings);

}  // namespace rf
