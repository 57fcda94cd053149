// Reading and writing direction sets (rf/set/1) and direction lists given as theta/phi or unit vectors.
#pragma once
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct DirectionSet {
  std::string convention = "rf-zup";
  int iteration = 0;
  std::vector<int> ids;
  std::vector<Vec3> dirs;
  std::vector<std::string> kernels;  // "" where the file names none
  std::vector<int> inserted;         // iteration of insertion
  // A set answered from a replay source (rig/replay.hpp): the source direction each one is (-1: none), and the
  // direction that was asked for before it was moved onto that source direction (NaN: none). Either may be shorter
  // than ids (the rest: none).
  std::vector<int> source_ids;
  std::vector<Vec3> requested;
  int source_id(size_t i) const { return i < source_ids.size() ? source_ids[i] : -1; }
};

// Reads and validates an rf/set/1 manifest: ids unique, angles finite. Errors name the file and the field.
// `doc`: when given, receives the manifest as read.
DirectionSet read_set(const std::string& path, json* doc = nullptr);
json set_to_json(const DirectionSet& set);
// The index of `id` in the set read from `path`; an id it has not is an error naming the file ("has no id 7").
size_t index_of(const DirectionSet& set, int id, const std::string& path);

// The median, over the directions, of the angle to the nearest other one: a set's own spacing (0 for fewer than 2).
double median_nearest_angle_rad(const std::vector<Vec3>& dirs);

// A direction from {"theta_rad", "phi_rad"} or {"dir": [x, y, z]} (unit within 1e-6). `field` names it in errors.
Vec3 parse_direction(const json& j, const std::string& field);

}  // namespace rf
