#include "device/gphoto.hpp"

#include <gphoto2/gphoto2-camera.h>
#include <gphoto2/gphoto2-port-info-list.h>
#include <gphoto2/gphoto2-port-result.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

GphotoSpec parse_gphoto_spec(const std::string& camera) {
  GphotoSpec s;
  if (camera == "gphoto2") return s;
  if (camera.rfind("gphoto2:", 0) != 0) throw Error("", "--camera", "\"" + camera + "\" is not gphoto2[:MODEL@PORT]");
  const std::string rest = camera.substr(8);
  const auto at = rest.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == rest.size())
    throw Error("", "--camera", "\"" + camera + "\": give both the model and the port, gphoto2:MODEL@PORT");
  s.model = rest.substr(0, at), s.port = rest.substr(at + 1);
  return s;
}

double shutter_seconds(const std::string& label) {
  std::string l = label;
  while (!l.empty() && (l.back() == 's' || l.back() == '"' || l.back() == ' ')) l.pop_back();
  char* end = nullptr;
  const auto slash = l.find('/');
  if (slash != std::string::npos) {
    const std::string num = l.substr(0, slash), den = l.substr(slash + 1);  // kept alive: end points into them
    const double a = std::strtod(num.c_str(), &end);
    if (*end) return NAN;
    const double b = std::strtod(den.c_str(), &end);
    return *end || !(b > 0) ? NAN : a / b;
  }
  const double v = std::strtod(l.c_str(), &end);
  return l.empty() || *end || !(v > 0) ? NAN : v;
}

int nearest_shutter(const std::vector<std::string>& choices, double t) {
  int best = -1;
  double best_d = INFINITY;
  for (size_t i = 0; i < choices.size(); ++i) {
    const double s = shutter_seconds(choices[i]);
    if (!(s > 0)) continue;
    const double d = std::abs(std::log(s / t));
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

int retry_busy(const std::function<int()>& fn, int tries, int delay_ms) {
  int rc = fn();
  for (int i = 1; i < tries && rc == GP_ERROR_CAMERA_BUSY; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    delay_ms *= 2;
    rc = fn();
  }
  return rc;
}

namespace {

// One camera session (RAII).
class Session {
 public:
  explicit Session(const std::string& spec_text) : spec_(spec_text) {
    ctx_ = gp_context_new();
    check(gp_camera_new(&cam_), "cannot create a camera");
    const GphotoSpec s = parse_gphoto_spec(spec_text);
    if (!s.model.empty()) {
      CameraAbilitiesList* al = nullptr;
      gp_abilities_list_new(&al);
      gp_abilities_list_load(al, ctx_);
      const int m = gp_abilities_list_lookup_model(al, s.model.c_str());
      CameraAbilities a;
      if (m < 0) {
        gp_abilities_list_free(al);
        fail(m, "no camera model \"" + s.model + "\" in libgphoto2");
      }
      gp_abilities_list_get_abilities(al, m, &a);
      gp_abilities_list_free(al);
      check(gp_camera_set_abilities(cam_, a), "cannot use model " + s.model);
      GPPortInfoList* pl = nullptr;
      gp_port_info_list_new(&pl);
      gp_port_info_list_load(pl);
      const int p = gp_port_info_list_lookup_path(pl, s.port.c_str());
      if (p < 0) {
        gp_port_info_list_free(pl);
        fail(p, "no port \"" + s.port + "\"");
      }
      GPPortInfo info;
      gp_port_info_list_get_info(pl, p, &info);
      const int rc = gp_camera_set_port_info(cam_, info);
      gp_port_info_list_free(pl);
      check(rc, "cannot use port " + s.port);
    }
    check(retry_busy([&] { return gp_camera_init(cam_, ctx_); }, 5, 200),
          "no camera answers (is it connected, switched on, and not mounted by another program?)");
  }
  ~Session() {
    gp_camera_exit(cam_, ctx_);
    gp_camera_unref(cam_);
    gp_context_unref(ctx_);
  }
  Camera* cam() { return cam_; }
  GPContext* ctx() { return ctx_; }
  void check(int rc, const std::string& what) const {
    if (rc < GP_OK) fail(rc, what);
  }
  [[noreturn]] void fail(int rc, const std::string& what) const {
    throw Error(spec_, "", what + ": " + gp_result_as_string(rc));
  }

 private:
  std::string spec_;
  Camera* cam_ = nullptr;
  GPContext* ctx_ = nullptr;
};

void download(Session& s, const std::string& folder, const std::string& name, const std::string& dest) {
  CameraFile* file = nullptr;
  gp_file_new(&file);
  std::unique_ptr<CameraFile, int (*)(CameraFile*)> guard(file, &gp_file_unref);
  s.check(
      retry_busy(
          [&] { return gp_camera_file_get(s.cam(), folder.c_str(), name.c_str(), GP_FILE_TYPE_NORMAL, file, s.ctx()); },
          5, 200),
      "cannot download " + folder + "/" + name);
  const char* data = nullptr;
  unsigned long size = 0;
  s.check(gp_file_get_data_and_size(file, &data, &size), "cannot read the downloaded " + folder + "/" + name);
  write_bytes(dest, std::string(data, size));
}

std::pair<std::string, std::string> split_path(const std::string& p) {
  const auto slash = p.find_last_of('/');
  if (slash == std::string::npos) return {"/", p};
  return {slash == 0 ? "/" : p.substr(0, slash), p.substr(slash + 1)};
}

}  // namespace

std::vector<std::string> gphoto_list(const std::string& camera, const std::string& folder) {
  Session s(camera);
  CameraList* list = nullptr;
  gp_list_new(&list);
  std::unique_ptr<CameraList, int (*)(CameraList*)> guard(list, &gp_list_free);
  s.check(gp_camera_folder_list_files(s.cam(), folder.c_str(), list, s.ctx()), "cannot list " + folder);
  std::vector<std::string> names;
  for (int i = 0; i < gp_list_count(list); ++i) {
    const char* n = nullptr;
    gp_list_get_name(list, i, &n);
    names.push_back(folder == "/" ? "/" + std::string(n) : folder + "/" + n);
  }
  return names;
}

void gphoto_download(const std::string& camera, const std::string& camera_path, const std::string& dest) {
  Session s(camera);
  const auto [folder, name] = split_path(camera_path);
  download(s, folder, name, dest);
}

std::string exposure_label(double t) {
  char b[32];
  const double inv = 1 / t;
  if (t < 1 && std::abs(inv - std::round(inv)) < 1e-6 * inv)
    std::snprintf(b, sizeof b, "1/%.0f", std::round(inv));
  else
    std::snprintf(b, sizeof b, "%g", t);
  return b;
}

bool flicker_safe(double t) {
  const double k = t / 0.02;
  return std::abs(k - std::round(k)) < 1e-6 && std::round(k) >= 1;
}

std::vector<GphotoFrame> gphoto_bracket(const std::string& camera, const std::vector<double>& exposures_s,
                                        const std::string& out_dir, int first_frame) {
  Session s(camera);
  std::vector<GphotoFrame> frames;
  for (size_t k = 0; k < exposures_s.size(); ++k) {
    CameraWidget* w = nullptr;
    std::string label = exposure_label(exposures_s[k]);
    double t = exposures_s[k];
    if (gp_camera_get_single_config(s.cam(), "shutterspeed", &w, s.ctx()) >= GP_OK) {
      std::vector<std::string> choices;
      for (int i = 0; i < gp_widget_count_choices(w); ++i) {
        const char* c = nullptr;
        gp_widget_get_choice(w, i, &c);
        choices.push_back(c);
      }
      const int best = nearest_shutter(choices, exposures_s[k]);
      if (best < 0) {
        gp_widget_free(w);
        throw Error(camera, "shutterspeed", "offers no shutter speed in seconds");
      }
      label = choices[best], t = shutter_seconds(label);
      gp_widget_set_value(w, label.c_str());
      s.check(retry_busy([&] { return gp_camera_set_single_config(s.cam(), "shutterspeed", w, s.ctx()); }, 5, 200),
              "cannot set the shutter speed " + label);
      gp_widget_free(w);
      if (std::abs(t / exposures_s[k] - 1) > 0.01)
        std::fprintf(stderr, "hdr-shoot: %s: %g s is not offered; took %s\n", camera.c_str(), exposures_s[k],
                     label.c_str());
    }
    CameraFilePath path;
    s.check(retry_busy([&] { return gp_camera_capture(s.cam(), GP_CAPTURE_IMAGE, &path, s.ctx()); }, 5, 200),
            "cannot capture");
    std::string name = path.name;
    const auto dot = name.find_last_of('.');
    const std::string dest =
        out_dir + "/frame-" + std::to_string(first_frame + k) + (dot == std::string::npos ? "" : name.substr(dot));
    download(s, path.folder, path.name, dest);
    frames.push_back({dest, t, label});
  }
  return frames;
}

}  // namespace rf
