// One adaptive iteration (paper section 8.2): projection errors per direction, triangle errors, and the
// circumcentres of the m worst triangles as the next directions; with the stopping rules of a session.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "field/field.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

// Inner products <I_a, I_b> (a <= b, by id) of the images after region and box filter; kept between iterations.
using InnerProducts = std::map<std::pair<int, int>, double>;
json inner_to_json(const InnerProducts& p, const json& image_config);
// Reads a cache; an empty map if its image configuration (folder, region, box) is not `image_config`.
InnerProducts inner_from_json(const json& doc, const json& image_config);

struct RefineOptions {
  int m = 16;                                // directions added per iteration
  double min_radius_rad = 2 * M_PI / 180;    // triangles with a smaller circumradius are not refined
  double tolerance = 0;                      // triangles whose error relative to their images' energy is below
                                             // this are modelled well enough (0: refine while anything is left)
  int budget = 0;                            // images at most (0: no limit)
  double plateau = 0;                        // stop when the total error fell by less than this fraction ...
  int patience = 3;                          // ... in each of this many iterations in a row
  std::string images = "images";
  Roi roi;
  int box = 1;
};

struct Insertion {
  int id;
  Vec3 dir;
  std::array<int, 3> triangle_ids;
  double triangle_error, circumradius_rad;
  int rank;  // 1 = the worst triangle
  std::string note;
};

struct RefineResult {
  DirectionSet next;
  std::vector<double> error, norm2;            // per direction of the set (projection error, <I_i, I_i>)
  std::vector<double> tri_error, tri_relative;  // per triangle
  std::vector<Insertion> inserted;
  std::vector<std::pair<std::array<int, 3>, std::string>> skipped;
  double total_error = 0, total_norm2 = 0;
  std::string stop;                            // empty: go on
  int plateau_count = 0;
  long pairs_computed = 0, pairs_reused = 0;
  int images_read = 0;
};

// `previous_total` and `previous_plateau_count`: from the previous iteration's errors (negative: none).
RefineResult refine(const DirectionSet& set, const Triangulation& tri, const RefineOptions& opt,
                    const InnerProducts& cache, InnerProducts& inner_out, double previous_total,
                    int previous_plateau_count);

}  // namespace rf
