// Two-level reflectance fields (paper section 9) and their general case (section 10.1): which directions to
// record again with the wide kernel, and how to scale those images into the narrow field.
#pragma once
#include <vector>

#include "image/exr.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

enum class WideRule {
  // The paper's: directions of S_0 whose angle to every one-ring neighbour exceeds the threshold (default 9 deg).
  paper,
  // From the local sampling density (section 10.1): any direction whose nearest one-ring neighbour is farther than
  // the narrow kernel's limit (its d50%, 4.286 deg) can not hold the narrow kernel's frequencies without aliasing,
  // so it is recorded with the wide kernel.
  density,
};

// Vertex indices (of `tri`) to record with the wide kernel. `set` gives each direction's iteration of insertion.
std::vector<int> select_wide(const Triangulation& tri, const DirectionSet& set, WideRule rule, double threshold_rad);

// Per-channel scale for the wide image of vertex i: the mean, over i and its one-ring, of the narrow images'
// per-channel pixel sums, divided by the wide image's per-channel pixel sum (1 where that sum is 0).
// (two-level combine --scale global uses one factor: the sum of these means over all wide images divided by the
// sum of their pixel sums; it corrects the kernels' brightness ratio without following local changes.)
// narrow_sums: per vertex, the per-channel pixel sums of its narrow image.
std::array<double, 3> wide_scale(const Triangulation& tri, int i, const std::vector<std::array<double, 3>>& narrow_sums,
                                 const Image& wide);

std::array<double, 3> pixel_sums(const Image& img);

}  // namespace rf
