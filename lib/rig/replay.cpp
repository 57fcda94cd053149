#include "rig/replay.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "image/jpeg.hpp"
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

std::vector<LpEntry> read_lp(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line;
  int lineno = 0;
  long count = -1;
  int count_line = 0;
  std::vector<LpEntry> out;
  const std::string dir = folder_of(path);
  while (std::getline(in, line)) {
    ++lineno;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = "line " + std::to_string(lineno);
    std::istringstream ls(line);
    if (count < 0) {
      if (!(ls >> count) || count < 0 || !(ls >> std::ws).eof())
        throw Error(path, where, "expected the number of images, got \"" + line + "\"");
      count_line = lineno;
      continue;
    }
    LpEntry e;
    double x, y, z;
    if (!(ls >> e.file >> x >> y >> z) || !(ls >> std::ws).eof())
      throw Error(path, where, "expected \"file x y z\", got \"" + line + "\"");
    Vec3 v(x, y, z);
    if (!v.allFinite()) throw Error(path, where, "direction is not finite");
    const double len = v.norm();
    if (std::abs(len - 1) > 1e-3) {
      std::ostringstream msg;
      msg << "direction (" << x << ", " << y << ", " << z << ") is not a unit vector (length " << len << ")";
      throw Error(path, where, msg.str());
    }
    e.dir = v / len;
    if (e.dir.z() < -1e-9) throw Error(path, where, "direction points away from the camera (z < 0)");
    if (!file_exists(dir + "/" + e.file)) throw Error(path, where, "image " + e.file + " does not exist");
    out.push_back(e);
  }
  if (count < 0) throw Error(path, "", "empty: expected the number of images on the first line");
  if (static_cast<long>(out.size()) != count)
    throw Error(path, "line " + std::to_string(count_line),
                "says " + std::to_string(count) + " images, the file lists " + std::to_string(out.size()));
  return out;
}

std::string lp_text(const std::vector<LpEntry>& entries) {
  std::ostringstream s;
  s.precision(9);
  s << entries.size() << "\n";
  for (const auto& e : entries) s << e.file << " " << e.dir.x() << " " << e.dir.y() << " " << e.dir.z() << "\n";
  return s.str();
}

DenseSource open_dense_source(const std::string& spec) {
  DenseSource s;
  if (ends_with(lower(spec), ".lp")) {
    s.root = folder_of(spec);
    s.convention = "rti-lp";
    s.kernel = "rti";
    const auto entries = read_lp(spec);
    for (size_t i = 0; i < entries.size(); ++i) {
      s.ids.push_back(static_cast<int>(i));
      s.dirs.push_back(entries[i].dir);
      s.files.push_back(s.root + "/" + entries[i].file);
    }
    return s;
  }
  s.root = spec;
  const DirectionSet set = read_set(spec + "/set.json");
  s.convention = set.convention;
  s.kernel = set.kernels.empty() ? "" : set.kernels[0];
  s.ids = set.ids;
  s.dirs = set.dirs;
  for (int id : set.ids) s.files.push_back(spec + "/images/" + std::to_string(id) + ".exr");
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

Image read_source_image(const DenseSource& s, int i) {
  const std::string& f = s.files[i];
  const std::string l = lower(f);
  Image img = (ends_with(l, ".jpg") || ends_with(l, ".jpeg")) ? read_jpeg_linear(f) : read_exr(f);
  check_finite(img, f);
  return img;
}

}  // namespace rf
