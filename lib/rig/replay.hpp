// The replay camera: answers a capture request for a direction from an existing dense data set with the nearest
// recorded direction. Sources: our own dense sets (a folder with set.json and images/<id>.exr) and RTI captures
// (.lp files: the count, then "file x y z" per image; x right, y up, z toward the camera, which is above the
// object looking down, so an .lp vector is our direction as it is, theta measured from the camera axis).
#pragma once
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct LpEntry {
  std::string file;  // as written in the .lp (relative to the .lp's folder)
  Vec3 dir;
};

// Robust reader: blank lines and trailing spaces or CR are ignored; a count that does not match the entries,
// a line that is not "file x y z", a vector not of unit length (within 1e-3; within it, normalised), a direction
// below the horizon, or a missing image file is an error naming the line.
std::vector<LpEntry> read_lp(const std::string& path);
std::string lp_text(const std::vector<LpEntry>& entries);

struct DenseSource {
  std::string root, convention, kernel;  // kernel: from the set ("" if unknown, "rti" for .lp)
  std::vector<int> ids;
  std::vector<Vec3> dirs;
  std::vector<std::string> files;  // full paths
};

// `spec` is a folder holding set.json (images in <folder>/images/<id>.exr) or an .lp file.
DenseSource open_dense_source(const std::string& spec);
// Index of the recorded direction nearest to d (ties: the lower index).
int nearest(const DenseSource& s, const Vec3& d);
// The recorded image (EXR as is; JPEG decoded to linear through the sRGB curve).
Image read_source_image(const DenseSource& s, int index);

}  // namespace rf
