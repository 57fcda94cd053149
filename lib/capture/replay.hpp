// The replay camera: answers a capture request for a direction from an existing dense data set with the nearest
// recorded direction. Sources: our own dense sets (a folder with set.json and images/<id>.exr) and RTI captures
// (.lp files: the count, then "file x y z" per image; x right, y up, z toward the camera, which is above the
// object looking down, so an .lp vector is our direction as it is, theta measured from the camera axis).
#pragma once
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "sphere/direction.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

struct LpEntry {
  std::string file;  // as written in the .lp (relative to the .lp's folder, or absolute)
  Vec3 dir;
};

// .lp files as real light domes write them (cnr-isti-vclab/relight reads them so): a UTF-8 byte-order mark, CRLF,
// blank or whitespace-only lines and no final newline are fine; a file name may hold spaces (the last three numbers
// on the line are the vector); light positions rather than unit vectors are normalised; a light up to 1 degree
// below the horizon goes onto it. A count that differs from the entries, or an entry whose image is missing, is a
// note (the entries with an image are used). Each of these is said once per file, in `notes`; with `strict`, each
// is an error. Always errors, naming the line: not "file x y z", a vector that is not finite or zero, a light more
// than 1 degree below the horizon, the same direction on two lines (within the triangulation's separation), no
// entry left. An absolute image path is read as it is.
struct LpRead {
  std::vector<LpEntry> entries;
  std::vector<int> lines;          // the line of each entry
  std::vector<std::string> notes;  // "FILE: what was done", one per kind
};
LpRead read_lp(const std::string& path, bool strict = false);
std::string lp_text(const std::vector<LpEntry>& entries);

struct DenseSource {
  std::string root, convention, kernel;  // kernel: from the set ("" if unknown, "rti" for .lp)
  std::vector<int> ids;
  std::vector<Vec3> dirs;
  std::vector<std::string> files;  // full paths
};

// `spec` is a folder holding set.json (images in <folder>/images/<id>.exr) or an .lp file (its notes in *notes).
DenseSource open_dense_source(const std::string& spec, std::vector<std::string>* notes = nullptr, bool strict = false);
// Index of the recorded direction nearest to d (ties: the lower index).
int nearest(const DenseSource& s, const Vec3& d);
// The index of the source's entry with this id (-1: none).
int source_index(const DenseSource& s, int id);

// What answers each direction of `set`, a source image at most once: a direction that names its source_id gets that
// entry (refused if the source has none or its direction differs, or two directions name one); the others, in the
// set's order, the nearest entry not yet used among those `allowed` (empty: all), refused when none is left.
// `where`: the set's file, for messages.
std::vector<int> answer_requests(const DenseSource& s, const DirectionSet& set, const std::vector<char>& allowed,
                                 const std::string& where);
// The entries of `pool` (an rf/set/1 whose directions name their source_id): the mask answer_requests takes.
std::vector<char> pool_mask(const DenseSource& s, const DirectionSet& pool, const std::string& where);
// A held-out reference: round(fraction * size) entries drawn at random (seeded; the same seed, the same draw), in
// the source's order. The rest is the pool the field may be captured from.
std::vector<int> draw_reference(const DenseSource& s, double fraction, unsigned seed);
// The draw as two sets whose directions name their source_id: the pool (ids: the source's) and the reference (ids
// 0, 1, ...). Refused when fewer than 3 directions are left for the field.
struct SourceSplit {
  DirectionSet pool, reference;
};
SourceSplit split_source(const DenseSource& s, double fraction, unsigned seed, const std::string& where);
// The set as the camera will light it: each direction moved onto the source direction that answers it
// (answer_requests), the request kept beside it. far: how many moved farther than the source's spacing.
struct Snapped {
  DirectionSet set;
  int far = 0;
  double worst_rad = 0, spacing_rad = 0;
};
Snapped snap_set(const DenseSource& s, const DirectionSet& request, const std::vector<char>& allowed,
                 const std::string& where);

// The recorded image: OpenEXR as it is; 16-bit PNG and TIFF linear (0-65535 for 0-1); 8-bit JPEG and PNG decoded
// to linear through the sRGB curve.
Image read_source_image(const DenseSource& s, int index);
// Source image `index` as the image of direction `id`, which asked for `requested`: its attributes say the
// direction lit, the request, the source entry and the convention. Another size than `first` is an error.
Image replayed_image(const DenseSource& s, int index, int id, const Vec3& requested, const Image& first);

}  // namespace rf
