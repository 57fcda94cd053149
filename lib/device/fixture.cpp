#include "device/fixture.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <pugixml.hpp>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"

namespace rf {

namespace {

bool contains_ci(std::string s, std::string what) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  std::transform(what.begin(), what.end(), what.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.find(what) != std::string::npos;
}

FixtureDef load_qxf(const std::string& path, const std::string& want_mode) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(path.c_str());
  if (!ok) throw Error(path, "", std::string("not a QLC+ fixture (XML: ") + ok.description() + ")");
  const pugi::xml_node root = doc.child("FixtureDefinition");
  if (!root) throw Error(path, "", "not a QLC+ fixture (no FixtureDefinition)");
  FixtureDef f;
  f.file = path;
  f.model = std::string(root.child_value("Manufacturer")) + " " + root.child_value("Model");
  pugi::xml_node mode;
  size_t most = 0;
  for (pugi::xml_node m : root.children("Mode")) {
    const size_t n = static_cast<size_t>(std::distance(m.children("Channel").begin(), m.children("Channel").end()));
    if (want_mode.empty() ? n > most : want_mode == m.attribute("Name").value()) mode = m, most = n;
    if (!want_mode.empty() && mode) break;
  }
  if (!mode)
    throw Error(path, "Mode", want_mode.empty() ? "the fixture has no mode" : "has no mode \"" + want_mode + "\"");
  f.mode = mode.attribute("Name").value();
  std::map<std::string, pugi::xml_node> channels;
  for (pugi::xml_node c : root.children("Channel")) channels[c.attribute("Name").value()] = c;
  for (pugi::xml_node c : mode.children("Channel")) {
    const int offset = c.attribute("Number").as_int(-1);
    const std::string name = c.child_value();
    const auto it = channels.find(name);
    if (offset < 0 || it == channels.end())
      throw Error(path, "Mode " + f.mode, "names an unknown channel \"" + name + "\"");
    f.channels = std::max(f.channels, offset + 1);
    const pugi::xml_node ch = it->second;
    const std::string preset = ch.attribute("Preset").value(), group = ch.child_value("Group");
    if (preset == "PositionPan")
      f.pan = offset;
    else if (preset == "PositionPanFine")
      f.pan_fine = offset;
    else if (preset == "PositionTilt")
      f.tilt = offset;
    else if (preset == "PositionTiltFine")
      f.tilt_fine = offset;
    else if (preset == "IntensityMasterDimmer" || preset == "IntensityDimmer")
      f.dimmer = offset;
    int first_open = -1, first_close = -1;
    for (pugi::xml_node cap : ch.children("Capability")) {
      const std::string cp = cap.attribute("Preset").value(), text = cap.child_value();
      const int lo = cap.attribute("Min").as_int(), hi = cap.attribute("Max").as_int();
      if (cp == "ShutterOpen" && first_open < 0) first_open = lo;
      if (cp == "ShutterClose" && first_close < 0) first_close = lo;
      if (contains_ci(name, "iris") && contains_ci(text, "0-100%"))
        f.iris = offset, f.iris_closed = lo, f.iris_open = hi;
      if (contains_ci(text, "frost") && f.frost < 0) f.frost = offset, f.frost_on = (lo + hi) / 2;
    }
    if (group == "Shutter" && first_open >= 0 && f.shutter < 0)
      f.shutter = offset, f.shutter_open = first_open, f.shutter_closed = std::max(0, first_close);
  }
  // the frost channel's open slot
  if (f.frost >= 0)
    for (pugi::xml_node c : mode.children("Channel"))
      if (c.attribute("Number").as_int(-1) == f.frost)
        for (pugi::xml_node cap : channels[c.child_value()].children("Capability"))
          if (contains_ci(cap.child_value(), "open")) {
            f.frost_off = cap.attribute("Min").as_int();
            break;
          }
  // the mode's Physical overrides the fixture's
  pugi::xml_node focus = mode.child("Physical").child("Focus");
  if (!focus) focus = root.child("Physical").child("Focus");
  f.pan_max_deg = focus.attribute("PanMax").as_double(), f.tilt_max_deg = focus.attribute("TiltMax").as_double();
  return f;
}

int percent(const json& v) { return std::atoi(v.get<std::string>().c_str()); }

FixtureDef load_ofl(const std::string& path, const std::string& want_mode) {
  const json doc = with_file(path, [&] { return json::parse(read_text(path)); });
  if (!doc.contains("availableChannels") || !doc.contains("modes"))
    throw Error(path, "", "not an Open Fixture Library fixture (no availableChannels or modes)");
  FixtureDef f;
  f.file = path;
  f.model = doc.value("name", std::string("?"));
  const json* mode = nullptr;
  for (const auto& m : doc["modes"]) {
    if (want_mode.empty() ? !mode || m["channels"].size() > (*mode)["channels"].size()
                          : m.value("name", "") == want_mode)
      mode = &m;
    if (!want_mode.empty() && mode) break;
  }
  if (!mode)
    throw Error(path, "modes", want_mode.empty() ? "the fixture has no mode" : "has no mode \"" + want_mode + "\"");
  f.mode = mode->value("name", std::string());
  f.channels = static_cast<int>((*mode)["channels"].size());
  std::map<std::string, std::string> fine_of;  // fine alias -> coarse channel
  bool closed_seen = false;
  for (const auto& [name, ch] : doc["availableChannels"].items())
    for (const auto& a : ch.value("fineChannelAliases", json::array())) fine_of[a.get<std::string>()] = name;
  for (int offset = 0; offset < f.channels; ++offset) {
    const json& key = (*mode)["channels"][offset];
    if (key.is_null()) continue;
    const std::string name = key;
    if (fine_of.count(name)) {
      const json& coarse = doc["availableChannels"][fine_of[name]];
      const std::string type = coarse.contains("capability") ? coarse["capability"].value("type", "") : "";
      if (type == "Pan") f.pan_fine = offset;
      if (type == "Tilt") f.tilt_fine = offset;
      continue;
    }
    if (!doc["availableChannels"].contains(name))
      throw Error(path, "modes", "names an unknown channel \"" + name + "\"");
    const json& ch = doc["availableChannels"][name];
    json caps =
        ch.contains("capabilities") ? ch["capabilities"] : json::array({ch.value("capability", json::object())});
    for (const auto& cap : caps) {
      const std::string type = cap.value("type", "");
      const json range = cap.value("dmxRange", json::array({0, 255}));
      const int lo = range[0], hi = range[1];
      if (type == "Pan")
        f.pan = offset;
      else if (type == "Tilt")
        f.tilt = offset;
      else if (type == "Intensity")
        f.dimmer = offset;
      else if (type == "ShutterStrobe" && cap.value("shutterEffect", "") == "Open" && f.shutter != offset)
        f.shutter = offset, f.shutter_open = lo;
      else if (type == "ShutterStrobe" && cap.value("shutterEffect", "") == "Closed" && !closed_seen)
        f.shutter_closed = lo, closed_seen = true;
      else if (type == "Iris" && cap.contains("openPercentStart")) {
        f.iris = offset;
        const bool rising = percent(cap["openPercentStart"]) <= percent(cap.value("openPercentEnd", json("100%")));
        f.iris_closed = rising ? lo : hi, f.iris_open = rising ? hi : lo;
      } else if (type == "Frost" && f.frost < 0)
        f.frost = offset, f.frost_on = (lo + hi) / 2;
    }
    if (offset == f.frost)
      for (const auto& cap : caps)
        if (cap.value("type", "") == "NoFunction" || contains_ci(cap.value("comment", ""), "open")) {
          f.frost_off = cap["dmxRange"][0];
          break;
        }
  }
  const json focus = doc.value("physical", json::object()).value("focus", json::object());
  f.pan_max_deg = focus.value("panMax", 0.0), f.tilt_max_deg = focus.value("tiltMax", 0.0);
  return f;
}

int to_u16(double deg, double max_deg) {
  return static_cast<int>(std::lround(std::clamp(deg / max_deg, 0.0, 1.0) * 65535));
}

}  // namespace

FixtureDef load_fixture(const std::string& path, const std::string& mode) {
  if (!file_exists(path)) throw Error(path, "", "no such fixture file");
  const bool qxf = path.size() > 4 && path.substr(path.size() - 4) == ".qxf";
  FixtureDef f = qxf ? load_qxf(path, mode) : load_ofl(path, mode);
  if (f.pan < 0 || f.tilt < 0)
    throw Error(path, "", "is not a moving head: no pan or tilt channel in mode \"" + f.mode + "\"");
  if (!(f.pan_max_deg > 0 && f.tilt_max_deg > 0)) throw Error(path, "", "gives no pan and tilt range in degrees");
  return f;
}

void write_head(const FixtureDef& f, int address, const HeadState& s, std::array<uint8_t, 512>& u) {
  if (address < 1 || address + f.channels - 1 > 512)
    throw Error("", "address",
                std::to_string(address) + " puts the fixture's " + std::to_string(f.channels) +
                    " channels outside the universe (1-512)");
  auto set = [&](int offset, int v) {
    if (offset >= 0) u[address - 1 + offset] = static_cast<uint8_t>(std::clamp(v, 0, 255));
  };
  const int pan = to_u16(s.pan_deg, f.pan_max_deg), tilt = to_u16(s.tilt_deg, f.tilt_max_deg);
  set(f.pan, f.pan_fine >= 0 ? pan >> 8 : (pan + 128) >> 8), set(f.pan_fine, pan & 255);
  set(f.tilt, f.tilt_fine >= 0 ? tilt >> 8 : (tilt + 128) >> 8), set(f.tilt_fine, tilt & 255);
  set(f.shutter, s.on ? f.shutter_open : f.shutter_closed);
  set(f.dimmer, s.on ? 255 : 0);
  set(f.iris, static_cast<int>(std::lround(f.iris_closed + (f.iris_open - f.iris_closed) *
                                                               std::clamp(s.iris_percent, 0.0, 100.0) / 100)));
  set(f.frost, s.frost ? f.frost_on : f.frost_off);
}

HeadState read_head(const FixtureDef& f, int address, const std::array<uint8_t, 512>& u) {
  auto get = [&](int offset) { return offset >= 0 ? static_cast<int>(u[address - 1 + offset]) : 0; };
  HeadState s;
  const int pan = (get(f.pan) << 8) | get(f.pan_fine), tilt = (get(f.tilt) << 8) | get(f.tilt_fine);
  s.pan_deg = pan / 65535.0 * f.pan_max_deg, s.tilt_deg = tilt / 65535.0 * f.tilt_max_deg;
  s.on = (f.dimmer < 0 || get(f.dimmer) > 0) && (f.shutter < 0 || get(f.shutter) == f.shutter_open);
  if (f.iris >= 0) s.iris_percent = 100.0 * (get(f.iris) - f.iris_closed) / (f.iris_open - f.iris_closed);
  s.frost = f.frost >= 0 && get(f.frost) == f.frost_on;
  return s;
}

}  // namespace rf
