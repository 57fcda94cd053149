#include "sphere/direction_set.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "core/error.hpp"

namespace rf {

size_t index_of(const DirectionSet& set, int id, const std::string& path) {
  for (size_t i = 0; i < set.ids.size(); ++i)
    if (set.ids[i] == id) return i;
  throw Error(path, "directions", "has no id " + std::to_string(id));
}

double median_nearest_angle_rad(const std::vector<Vec3>& dirs) {
  if (dirs.size() < 2) return 0;
  std::vector<double> nn;  // the largest cosine to another direction, per direction
  for (size_t a = 0; a < dirs.size(); ++a) {
    double best = -2;
    for (size_t b = 0; b < dirs.size(); ++b)
      if (a != b) best = std::max(best, dirs[a].dot(dirs[b]));
    nn.push_back(best);
  }
  std::nth_element(nn.begin(), nn.begin() + static_cast<long>(nn.size() / 2), nn.end(), std::greater<double>());
  return std::acos(std::clamp(nn[nn.size() / 2], -1.0, 1.0));
}

Vec3 parse_direction(const json& j, const std::string& field) {
  if (j.contains("dir")) {
    const json& d = j["dir"];
    if (!d.is_array() || d.size() != 3) throw Error("", field + ".dir", "expected [x, y, z]");
    Vec3 v;
    for (int c = 0; c < 3; ++c) {
      if (!d[c].is_number()) throw Error("", field + ".dir", "expected three numbers");
      v[c] = d[c].get<double>();
    }
    if (!v.allFinite()) throw Error("", field + ".dir", "is not finite");
    const double len = v.norm();
    if (std::abs(len - 1.0) > 1e-6)
      throw Error("", field + ".dir", "is not a unit vector (length " + std::to_string(len) + "); normalise it");
    return v / len;
  }
  if (!j.contains("theta_rad") || !j.contains("phi_rad") || !j["theta_rad"].is_number() || !j["phi_rad"].is_number())
    throw Error("", field, "needs theta_rad and phi_rad (or dir)");
  const double t = j["theta_rad"].get<double>(), p = j["phi_rad"].get<double>();
  if (!std::isfinite(t)) throw Error("", field + ".theta_rad", "is not finite");
  if (!std::isfinite(p)) throw Error("", field + ".phi_rad", "is not finite");
  return dir_from_theta_phi(t, p);
}

DirectionSet read_set(const std::string& path, json* doc_out) {
  json doc = read_manifest(path, "set");
  return with_file(path, [&] {
    DirectionSet s;
    s.convention = doc["convention"].get<std::string>();
    s.iteration = doc["iteration"].get<int>();
    std::set<int> seen;
    const json& ds = doc["directions"];
    for (size_t i = 0; i < ds.size(); ++i) {
      const std::string field = "directions[" + std::to_string(i) + "]";
      const int id = ds[i]["id"].get<int>();
      if (!seen.insert(id).second) throw Error("", field + ".id", "id " + std::to_string(id) + " appears twice");
      s.ids.push_back(id);
      s.dirs.push_back(parse_direction(ds[i], field));
      s.kernels.push_back(ds[i].value("kernel", ""));
      s.inserted.push_back(ds[i].value("iteration", 0));
      s.source_ids.push_back(ds[i].value("source_id", -1));
      s.requested.push_back(
          ds[i].contains("requested_theta_rad")
              ? dir_from_theta_phi(ds[i]["requested_theta_rad"].get<double>(), ds[i]["requested_phi_rad"].get<double>())
              : Vec3::Constant(NAN));
    }
    if (doc_out) *doc_out = std::move(doc);
    return s;
  });
}

json set_to_json(const DirectionSet& s) {
  json dirs = json::array();
  for (size_t i = 0; i < s.dirs.size(); ++i) {
    json d{{"id", s.ids[i]}, {"theta_rad", theta_of(s.dirs[i])}, {"phi_rad", phi_of(s.dirs[i])}};
    if (!s.kernels[i].empty()) d["kernel"] = s.kernels[i];
    d["iteration"] = s.inserted[i];
    if (s.source_id(i) >= 0) d["source_id"] = s.source_ids[i];
    if (i < s.requested.size() && s.requested[i].allFinite()) {
      d["requested_theta_rad"] = theta_of(s.requested[i]);
      d["requested_phi_rad"] = phi_of(s.requested[i]);
      d["requested_angle_rad"] = angle_between(s.requested[i], s.dirs[i]);
    }
    dirs.push_back(std::move(d));
  }
  json doc{{"schema", schema_id("set")}, {"convention", s.convention}, {"iteration", s.iteration}};
  doc["directions"] = std::move(dirs);  // moved in: an initializer list copies every value
  return doc;
}

}  // namespace rf
