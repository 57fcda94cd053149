// Two-level reflectance fields (paper section 9) and their general case (section 10.1): which directions to
// record again with the wide kernel, and how to scale those images into the narrow field.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

// The paper's rule: the vertices of S_0 (iteration 0 in `set`) whose angle to every one-ring neighbour exceeds
// the threshold (9 degrees in the paper), to record again with the wide kernel.
std::vector<int> select_wide(const Triangulation& tri, const DirectionSet& set, double threshold_rad);

struct KernelStep {
  std::string kernel;
  double limit_rad;  // the largest local spacing this kernel may sample; the last step takes everything
};
// From the local sampling density (section 10.1), for any number of kernels: a direction whose local spacing (its
// longest one-ring edge) exceeds a kernel's limit (the kernel's d50%: 4.286 degrees for the narrow one, Fig. 14)
// cannot hold that kernel's frequencies without aliasing, so it takes the next, wider kernel. Per vertex: the index
// of the narrowest kernel of `ladder` (narrow to wide) whose limit holds its local spacing.
std::vector<int> kernel_by_density(const Triangulation& tri, const std::vector<KernelStep>& ladder);
// "narrow:4.286,frost:6.923,wide": limits in degrees, the last without one.
std::vector<KernelStep> parse_kernel_ladder(const std::string& text);

std::array<double, 3> pixel_sums(const Image& img);

// How the wide images are scaled into the narrow field (two-level combine --scale).
enum class WideScale {
  local,   // per image: the mean, over its vertex and the one-ring, of the narrow images' per-channel pixel sums,
           // over the wide image's own (1 where that is 0); follows the field's local brightness (the paper's)
  global,  // one factor for all: the sum over the wide images of their local factor times their pixel sum, over
           // the sum of their pixel sums (the kernels' brightness ratio, what a real rig needs)
  none,
};
WideScale parse_wide_scale(const std::string& name);  // local, global, none
// Per vertex, the factor of its wide image (is_wide), {1, 1, 1} for the others. wide_sums: per vertex, the
// per-channel pixel sums of its wide image (read only where is_wide).
std::vector<std::array<double, 3>> two_level_scales(const Triangulation& tri,
                                                    const std::vector<std::array<double, 3>>& narrow_sums,
                                                    const std::vector<std::array<double, 3>>& wide_sums,
                                                    const std::vector<char>& is_wide, WideScale mode);

}  // namespace rf
