#include "capture/replay.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <random>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "field/field.hpp"
#include "hdr/bracket.hpp"
#include "image/jpeg.hpp"
#include "image/png.hpp"
#include "sphere/direction_set.hpp"

namespace rf {
namespace {
std::string folder_of(const std::string& path) {
  const auto s = path.find_last_of('/');
  return s == std::string::npos ? "." : path.substr(0, s);
}
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

LpRead read_lp(const std::string& path, bool strict) {
  std::string text = read_text(path);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
  std::istringstream in(text);
  std::string line;
  int lineno = 0, count_line = 0;
  long count = -1;
  LpRead r;
  const std::string dir = folder_of(path);
  auto num = [](const std::string& t, double* v) {
    char* end = nullptr;
    *v = std::strtod(t.c_str(), &end);
    return !t.empty() && *end == 0;
  };
  int normalised = 0, onto_horizon = 0;
  double len_min = 1e300, len_max = 0, below_max = 0;
  std::vector<int> missing;
  std::vector<std::string> missing_files;
  int outside = 0;
  const double separation = std::sin(0.001 * M_PI / 180);  // the triangulation's (TriangulationOptions)
  while (std::getline(in, line)) {
    ++lineno;
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    line.erase(0, first);
    const std::string where = "line " + std::to_string(lineno);
    if (count < 0) {
      std::istringstream ls(line);
      if (!(ls >> count) || count < 0 || !(ls >> std::ws).eof())
        throw Error(path, where, "expected the number of images, got \"" + line + "\"");
      count_line = lineno;
      continue;
    }
    // the last three fields are the vector; what comes before them, spaces and all, is the file
    std::vector<size_t> starts;
    for (size_t i = 0; i < line.size(); ++i)
      if (!std::isspace(static_cast<unsigned char>(line[i])) &&
          (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1]))))
        starts.push_back(i);
    double x = 0, y = 0, z = 0;
    auto field = [&](size_t k) {
      const size_t end = line.find_first_of(" \t", starts[k]);
      return line.substr(starts[k], end == std::string::npos ? std::string::npos : end - starts[k]);
    };
    const size_t n = starts.size();
    if (n < 4 || !num(field(n - 3), &x) || !num(field(n - 2), &y) || !num(field(n - 1), &z))
      throw Error(path, where, "expected \"file x y z\", got \"" + line + "\"");
    LpEntry e;
    e.file = line.substr(0, starts[n - 3]);
    while (!e.file.empty() && std::isspace(static_cast<unsigned char>(e.file.back()))) e.file.pop_back();
    Vec3 v(x, y, z);
    if (!v.allFinite()) throw Error(path, where, "direction is not finite");
    const double len = v.norm();
    if (len < 1e-9) throw Error(path, where, "direction (0, 0, 0) has no length");
    if (std::abs(len - 1) > 1e-3) {
      if (strict) {
        std::ostringstream msg;
        msg << "direction (" << x << ", " << y << ", " << z << ") is not a unit vector (length " << len << ")";
        throw Error(path, where, msg.str());
      }
      ++normalised, len_min = std::min(len_min, len), len_max = std::max(len_max, len);
    }
    e.dir = v / len;
    if (e.dir.z() < 0) {
      const double below = std::asin(-e.dir.z()) * 180 / M_PI;
      if (below > 1 || strict) {
        std::ostringstream msg;
        msg.precision(4);
        msg << "the light is " << below << " degrees below the horizon (z = " << z << ")"
            << (below > 1 ? "" : ": allowed without --strict (it goes onto the horizon)");
        throw Error(path, where, msg.str());
      }
      e.dir.z() = 0;
      e.dir.normalize();
      ++onto_horizon, below_max = std::max(below_max, below);
    }
    for (size_t k = 0; k < r.entries.size(); ++k)
      if ((r.entries[k].dir - e.dir).norm() < separation)
        throw Error(path, where,
                    "the same direction as line " + std::to_string(r.lines[k]) + " (" + r.entries[k].file + ")");
    const std::string image = !e.file.empty() && e.file[0] == '/' ? e.file : dir + "/" + e.file;
    if (!file_exists(image)) {
      if (strict) throw Error(path, where, "image " + image + " does not exist");
      missing.push_back(lineno), missing_files.push_back(image);
      continue;
    }
    if (e.file[0] == '/' || e.file.rfind("../", 0) == 0) ++outside;
    r.entries.push_back(e);
    r.lines.push_back(lineno);
  }
  if (count < 0) throw Error(path, "", "empty: expected the number of images on the first line");
  const long listed = static_cast<long>(r.entries.size() + missing.size());
  if (listed != count) {
    const std::string msg = "line " + std::to_string(count_line) + " says " + std::to_string(count) +
                            " images, the file lists " + std::to_string(listed);
    if (strict)
      throw Error(path, "line " + std::to_string(count_line),
                  "says " + std::to_string(count) + " images, the file lists " + std::to_string(listed));
    r.notes.push_back(path + ": " + msg + ": the " + std::to_string(listed) + " listed are read");
  }
  if (normalised) {
    std::ostringstream msg;
    msg.precision(3);
    msg << path << ": " << normalised << " of " << listed << " light vectors normalised (lengths " << len_min << " to "
        << len_max << ": light positions, not unit directions)";
    r.notes.push_back(msg.str());
  }
  if (onto_horizon) {
    std::ostringstream msg;
    msg.precision(3);
    msg << path << ": " << onto_horizon << " light" << (onto_horizon > 1 ? "s" : "") << " up to " << below_max
        << " degrees below the horizon put onto it";
    r.notes.push_back(msg.str());
  }
  if (!missing.empty()) {
    std::string ls;
    for (size_t k = 0; k < missing.size() && k < 5; ++k)
      ls += (k ? ", " : "") + std::to_string(missing[k]) + " " + missing_files[k];
    if (missing.size() > 5) ls += ", ...";
    r.notes.push_back(path + ": " + std::to_string(missing.size()) + " image" + (missing.size() > 1 ? "s" : "") +
                      " missing (line" + (missing.size() > 1 ? "s " : " ") + ls +
                      "): " + (missing.size() > 1 ? "those" : "that") + " light" +
                      (missing.size() > 1 ? "s are" : " is") + " left out");
  }
  if (outside)
    r.notes.push_back(path + ": " + std::to_string(outside) + " image" + (outside > 1 ? "s are" : " is") +
                      " outside the .lp's folder (an absolute path or ../): the capture is not in one folder");
  if (r.entries.empty()) throw Error(path, "", "no entry with an image: nothing to read");
  return r;
}

std::string lp_text(const std::vector<LpEntry>& entries) {
  std::ostringstream s;
  s.precision(9);
  s << entries.size() << "\n";
  for (const auto& e : entries) s << e.file << " " << e.dir.x() << " " << e.dir.y() << " " << e.dir.z() << "\n";
  return s.str();
}

DenseSource open_dense_source(const std::string& spec, std::vector<std::string>* notes, bool strict) {
  DenseSource s;
  if (ends_with(lower(spec), ".lp")) {
    s.root = folder_of(spec);
    s.convention = "rti-lp";
    s.kernel = "rti";
    const LpRead lp = read_lp(spec, strict);
    if (notes) *notes = lp.notes;
    for (size_t i = 0; i < lp.entries.size(); ++i) {
      s.ids.push_back(static_cast<int>(i));
      s.dirs.push_back(lp.entries[i].dir);
      const std::string& f = lp.entries[i].file;
      s.files.push_back(f[0] == '/' ? f : s.root + "/" + f);
    }
    return s;
  }
  s.root = spec;
  const DirectionSet set = read_set(spec + "/set.json");
  s.convention = set.convention;
  s.kernel = set.kernels.empty() ? "" : set.kernels[0];
  s.ids = set.ids;
  s.dirs = set.dirs;
  for (int id : set.ids) s.files.push_back(image_path(spec + "/images", id));
  return s;
}

int nearest(const DenseSource& s, const Vec3& d) {
  int best = -1;
  double best_dot = -2;
  for (size_t i = 0; i < s.dirs.size(); ++i) {
    const double c = s.dirs[i].dot(d);
    if (c > best_dot) best_dot = c, best = static_cast<int>(i);
  }
  if (best < 0) throw Error(s.root, "", "the dense data set holds no directions");
  return best;
}

Image replayed_image(const DenseSource& s, int index, int id, const Vec3& requested, const Image& first) {
  Image img = read_source_image(s, index);
  if (img.width != first.width || img.height != first.height)
    throw Error(s.files[index], "",
                "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", the first image (" +
                    s.files[0] + ") " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                    ": a capture's images must all be one size");
  img.attrs["id"] = std::to_string(id);
  img.attrs["kernel"] = s.kernel;
  img.attrs["theta_rad"] = attr_number(theta_of(s.dirs[index]));
  img.attrs["phi_rad"] = attr_number(phi_of(s.dirs[index]));
  img.attrs["requested_theta_rad"] = attr_number(theta_of(requested));
  img.attrs["requested_phi_rad"] = attr_number(phi_of(requested));
  img.attrs["source_id"] = std::to_string(s.ids[index]);
  img.attrs["convention"] = s.convention;
  return img;
}

int source_index(const DenseSource& s, int id) {
  for (size_t i = 0; i < s.ids.size(); ++i)
    if (s.ids[i] == id) return static_cast<int>(i);
  return -1;
}

std::vector<int> answer_requests(const DenseSource& s, const DirectionSet& set, const std::vector<char>& allowed,
                                 const std::string& where) {
  const size_t n = set.ids.size();
  std::vector<int> answer(n, -1), used_by(s.ids.size(), -1);
  for (size_t i = 0; i < n; ++i) {  // the directions that name their source entry take it first
    const int sid = set.source_id(i);
    if (sid < 0) continue;
    const std::string field = "directions[" + std::to_string(i) + "].source_id";
    const int k = source_index(s, sid);
    if (k < 0)
      throw Error(
          where, field,
          "is " + std::to_string(sid) + ", which " + s.root + " does not hold: the set was made for another source");
    if (angle_between(s.dirs[k], set.dirs[i]) > 1e-6)
      throw Error(where, field,
                  "is " + std::to_string(sid) + ", whose direction in " + s.root + " is " +
                      std::to_string(angle_between(s.dirs[k], set.dirs[i]) * 180 / M_PI) +
                      " degrees from this one: the set was made for another source");
    if (used_by[k] >= 0)
      throw Error(where, field,
                  "is " + std::to_string(sid) + ", as for id " + std::to_string(set.ids[used_by[k]]) +
                      ": a source image answers one direction of a field");
    used_by[k] = static_cast<int>(i), answer[i] = k;
  }
  for (size_t i = 0; i < n; ++i) {
    if (answer[i] >= 0) continue;
    int best = -1;
    double best_dot = -2;
    for (size_t k = 0; k < s.dirs.size(); ++k) {
      if (used_by[k] >= 0 || (!allowed.empty() && !allowed[k])) continue;
      const double c = s.dirs[k].dot(set.dirs[i]);
      if (c > best_dot) best_dot = c, best = static_cast<int>(k);
    }
    if (best < 0) {
      size_t open = 0;
      for (size_t k = 0; k < s.dirs.size(); ++k) open += allowed.empty() || allowed[k];
      throw Error(
          where, "",
          "asks for " + std::to_string(n) + " directions; the source has " + std::to_string(open) +
              (open < s.ids.size() ? " of its " + std::to_string(s.ids.size()) + " to answer from (the rest held out)"
                                   : " to answer from") +
              ", each used once: ask for fewer" + (open < s.ids.size() ? " or hold less out (REF_FRACTION)" : ""));
    }
    used_by[best] = static_cast<int>(i), answer[i] = best;
  }
  return answer;
}

std::vector<char> pool_mask(const DenseSource& s, const DirectionSet& pool, const std::string& where) {
  std::vector<char> mask(s.ids.size(), 0);
  for (size_t i = 0; i < pool.ids.size(); ++i) {
    const std::string field = "directions[" + std::to_string(i) + "].source_id";
    const int k = source_index(s, pool.source_id(i));
    if (pool.source_id(i) < 0) throw Error(where, field, "is missing: a pool names the source entry of each direction");
    if (k < 0 || angle_between(s.dirs[k], pool.dirs[i]) > 1e-6)
      throw Error(where, field,
                  "is " + std::to_string(pool.source_id(i)) + ", not a direction of " + s.root +
                      ": the pool was drawn from another source");
    mask[k] = 1;
  }
  return mask;
}

std::vector<int> draw_reference(const DenseSource& s, double fraction, unsigned seed) {
  const size_t n = s.ids.size();
  const size_t k = static_cast<size_t>(std::lround(fraction * static_cast<double>(n)));
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  std::mt19937 rng(seed);  // mt19937's sequence is fixed by the standard; the draw from it is ours
  for (size_t i = 0; i < k; ++i) std::swap(order[i], order[i + rng() % (n - i)]);
  std::vector<int> ref(order.begin(), order.begin() + static_cast<long>(k));
  std::sort(ref.begin(), ref.end());
  return ref;
}

SourceSplit split_source(const DenseSource& src, double fraction, unsigned seed, const std::string& where) {
  std::vector<char> held(src.ids.size(), 0);
  for (int k : draw_reference(src, fraction, seed)) held[k] = 1;
  SourceSplit out;
  for (size_t k = 0; k < src.ids.size(); ++k) {
    DirectionSet& s = held[k] ? out.reference : out.pool;
    s.ids.push_back(held[k] ? static_cast<int>(s.ids.size()) : src.ids[k]);
    s.dirs.push_back(src.dirs[k]), s.kernels.push_back(src.kernel), s.inserted.push_back(0);
    s.source_ids.push_back(src.ids[k]);
  }
  if (out.pool.ids.size() < 3)
    throw Error(
        where, "",
        "leaves " + std::to_string(out.pool.ids.size()) + " directions for the field; use a smaller --ref-fraction");
  return out;
}

Snapped snap_set(const DenseSource& src, const DirectionSet& request, const std::vector<char>& allowed,
                 const std::string& where) {
  Snapped r{request};
  DirectionSet& set = r.set;
  const std::vector<int> k = answer_requests(src, set, allowed, where);
  set.source_ids.resize(set.ids.size()), set.requested.resize(set.ids.size());
  for (size_t i = 0; i < set.ids.size(); ++i)
    set.requested[i] = set.dirs[i], set.dirs[i] = src.dirs[k[i]], set.source_ids[i] = src.ids[k[i]];
  r.spacing_rad = median_nearest_angle_rad(src.dirs);
  for (size_t i = 0; i < set.ids.size(); ++i) {
    const double off = angle_between(set.requested[i], set.dirs[i]);
    r.far += off > r.spacing_rad, r.worst_rad = std::max(r.worst_rad, off);
  }
  return r;
}

Image read_source_image(const DenseSource& s, int i) {
  const std::string& f = s.files[i];
  const std::string l = lower(f);
  Image img;
  if (ends_with(l, ".jpg") || ends_with(l, ".jpeg")) {
    img = read_jpeg_linear(f);
  } else if (ends_with(l, ".png") || ends_with(l, ".tif") || ends_with(l, ".tiff")) {
    double saturation = 0;
    if (is_linear_frame(f)) {
      img = read_linear_frame(f, &saturation);  // 16-bit: linear
    } else {                                    // 8-bit PNG: sRGB, as an RTI capture's JPEG
      const Image8 codes = read_png(f);
      img.width = codes.width, img.height = codes.height;
      img.rgb.resize(codes.rgb.size());
      for (size_t k = 0; k < codes.rgb.size(); ++k) img.rgb[k] = srgb_to_linear(codes.rgb[k] / 255.0f);
    }
  } else {
    img = read_exr(f);
  }
  check_finite(img, f);
  return img;
}

}  // namespace rf
