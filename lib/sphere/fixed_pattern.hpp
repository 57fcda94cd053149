// Fixed sampling patterns (paper section 7): virtual charges moved from pseudo-random starts to equilibrium.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sphere/direction.hpp"

namespace rf {

enum class PatternMode {
  // The paper's: `charges` on the whole sphere, keep those with z >= 0 (the count varies around charges/2).
  sphere,
  // Exactly `count` on the upper hemisphere: each charge has a mirror image at (x, y, -z); the 2*count charges
  // reach the equilibrium of a mirror-symmetric whole-sphere configuration. The image repels its charge from the
  // horizon, so no direction lies on or below it.
  hemisphere,
  // Exactly `count` on the golden-angle spiral (spiral_hemisphere), at once: no charges, no seed. For dense
  // references, where the equilibrium of tens of thousands of charges takes minutes to hours.
  spiral,
};

struct PatternOptions {
  int count = 256;  // hemisphere mode: directions; sphere mode: ignored when charges > 0 (default 2*count)
  int charges = 0;  // sphere mode: charges on the whole sphere (0 = 2*count)
  PatternMode mode = PatternMode::hemisphere;
  uint64_t seed = 1;
  int max_iterations = 20000;
  double gradient_tol = 1e-7;  // stop when the largest tangential force is below this times the mean radial force
};

struct Pattern {
  std::vector<Vec3> directions;  // upper hemisphere, sorted by theta then phi
  int charges = 0;               // charges on the whole sphere in the final configuration
  double energy = 0;             // Coulomb energy sum 1/r_ij of all charges (unit sphere)
  int iterations = 0;
  double max_force = 0;                    // largest tangential force on a charge at the end
  double min_nn_rad = 0, mean_nn_rad = 0;  // nearest-neighbour angles among `directions`
};

Pattern fixed_pattern(const PatternOptions& opt);

// Coulomb energy of points on the unit sphere (for tests and benchmarks).
double coulomb_energy(const std::vector<Vec3>& points);

// Smallest and mean nearest-neighbour angle (radians) of a direction set.
void nearest_neighbour_angles(const std::vector<Vec3>& dirs, double* min_rad, double* mean_rad);

}  // namespace rf

namespace rf {
// n directions on the golden-angle spiral over the upper hemisphere (equal-area rings; z from 1 - 1/(2n) down to
// 1/(2n)): a fast, nearly even set for tests and benchmarks where the charges' equilibrium is not the point.
std::vector<Vec3> spiral_hemisphere(int n);

// The ring that even charges of `density_n` directions put just above the horizon: spacing s of a regular lattice of
// that density (sqrt(3)/2 s^2 per direction over 2 pi: 4.82 degrees for 1024), at half a row above the horizon
// (sqrt(3)/4 s: z 0.037 for 1024), as many as fit at s, rounded up to a multiple of `multiple` (so that a session's
// counts stay multiples of its m), evenly in azimuth from half a step past phi = 0.
std::vector<Vec3> horizon_ring(int density_n, int multiple = 1);
}  // namespace rf
