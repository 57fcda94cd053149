#include "device/rig_setup.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"

namespace rf {

Rig read_rig(const std::string& path) {
  const json doc = read_manifest(path, "rig");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  Rig r;
  for (const auto& h : doc["heads"]) {
    RigHead head;
    head.name = h["name"];
    std::string file = h["fixture"];
    if (!file.empty() && file[0] != '/') file = dir + file;
    head.fixture = with_file(path, [&] { return load_fixture(file, h.value("mode", std::string())); });
    head.fixture.pan_max_deg = h.value("pan_max_deg", head.fixture.pan_max_deg);
    head.fixture.tilt_max_deg = h.value("tilt_max_deg", head.fixture.tilt_max_deg);
    head.address = h["address"];
    head.pan_speed_deg_s = h.value("pan_speed_deg_s", head.pan_speed_deg_s);
    head.tilt_speed_deg_s = h.value("tilt_speed_deg_s", head.tilt_speed_deg_s);
    head.settle_s = h.value("settle_s", head.settle_s);
    if (head.address < 1 || head.address + head.fixture.channels - 1 > 512)
      throw Error(path, "heads",
                  head.name + ": address " + std::to_string(head.address) + " puts its " +
                      std::to_string(head.fixture.channels) + " channels outside 1-512");
    for (const auto& other : r.heads)
      if (head.address < other.address + other.fixture.channels && other.address < head.address + head.fixture.channels)
        throw Error(path, "heads", head.name + " and " + other.name + " share DMX channels");
    r.heads.push_back(head);
  }
  return r;
}

RigState read_rig_state(const std::string& path, const Rig& rig) {
  RigState s;
  s.heads.resize(rig.heads.size());
  if (!file_exists(path)) return s;
  const json doc = read_manifest(path, "rig-state");
  for (int i = 0; i < 512; ++i) s.universe[i] = doc["universe"][i];
  s.sequence = doc["sequence"];
  for (size_t k = 0; k < rig.heads.size(); ++k)
    s.heads[k] = read_head(rig.heads[k].fixture, rig.heads[k].address, s.universe);
  return s;
}

void write_rig_state(const std::string& path, const Rig& rig, const RigState& s) {
  json heads = json::array();
  for (size_t k = 0; k < rig.heads.size(); ++k)
    heads.push_back({{"name", rig.heads[k].name},
                     {"on", s.heads[k].on},
                     {"pan_deg", s.heads[k].pan_deg},
                     {"tilt_deg", s.heads[k].tilt_deg},
                     {"iris_percent", s.heads[k].iris_percent},
                     {"frost", s.heads[k].frost}});
  json doc{{"schema", "rf/rig-state/1"},
           {"sequence", s.sequence},
           {"universe", std::vector<int>(s.universe.begin(), s.universe.end())},
           {"heads", heads}};
  write_manifest(path, doc, "rig-state");
}

void kernel_dmx(const std::string& kernel, double* iris, bool* frost) {
  if (kernel == "narrow") {
    *iris = 30, *frost = false;
    return;
  }
  if (kernel == "wide") {
    *iris = 100, *frost = true;
    return;
  }
  if (kernel.size() > 5 && kernel.substr(kernel.size() - 5) == ".json") {
    const json doc = read_manifest(kernel, "kernel");
    if (doc.contains("iris_percent") && doc.contains("frost")) {
      *iris = doc["iris_percent"], *frost = doc["frost"];
      return;
    }
    throw Error(kernel, "", "gives no DMX setting: add \"iris_percent\" and \"frost\" to the kernel file");
  }
  throw Error("", "--kernel",
              "\"" + kernel + "\" has no DMX setting (narrow, wide, or a kernel file with iris_percent and frost)");
}

double travel_s(const RigHead& h, const HeadState& from, const HeadState& to) {
  const double dp = std::abs(to.pan_deg - from.pan_deg) / h.pan_speed_deg_s;
  const double dt = std::abs(to.tilt_deg - from.tilt_deg) / h.tilt_speed_deg_s;
  return std::max(dp, dt) + h.settle_s;
}

}  // namespace rf
