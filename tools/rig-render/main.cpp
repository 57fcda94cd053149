// rig-render: the virtual rig's camera image for one light direction, or for every direction of a set; --fisheye: its
// fish-eye calibration camera's photograph of the tent as the DMX side left the heads.

#include <cstdio>
#include <map>

#include "capture/shoot.hpp"
#include "cli/analysis_options.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "field/field.hpp"
#include "sim/scene.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("rig-render", "Render the virtual light stage: a scene lit by an extended light (unit source power).");
  std::string scene_name = "bottle", kernel_name = "narrow", set_path, out = "", out_dir, record, rig_path, state_path;
  double theta_deg = -1, phi_deg = 0;
  int id = -1, fisheye = 0;
  rf::RenderOptions opt;
  bool half = false, quiet = false;
  tool.app.add_option("--scene", scene_name, "bottle, board, figure, mirror-sphere, diffuse-sphere, empty")
      ->check(CLI::IsMember(rf::scene_names()))
      ->capture_default_str();
  tool.app
      .add_option("--kernel", kernel_name,
                  "light kernel: narrow, wide, a kernel file (rf/kernel/1, .json), or "
                  "\"set\": each direction's own, from the set")
      ->capture_default_str();
  tool.app.add_option("--theta-deg", theta_deg, "light direction: angle from the zenith");
  tool.app.add_option("--phi-deg", phi_deg, "light direction: azimuth")->capture_default_str();
  tool.app.add_option("--set", set_path, "render the directions of this set (rf/set/1)");
  tool.app.add_option("--id", id, "with --set: only this id");
  tool.app.add_option("--out-dir", out_dir, "with --set: write <dir>/<id>.exr, skipping those already there");
  tool.app.add_option("-o,--output", out, "image to write (one direction)");
  tool.app.add_option("--width", opt.width, "pixels")->capture_default_str()->check(CLI::Range(1, 16384));
  tool.app.add_option("--height", opt.height, "pixels")->capture_default_str()->check(CLI::Range(1, 16384));
  tool.app.add_option("--kernel-rings", opt.kernel_rings, "quadrature rings over the light's extent")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  rf::AnalysisEntries analysis;
  rf::add_analysis_cache_options(tool.app, analysis);
  tool.app.add_option("--record", record, "with --set: write this capture manifest (rf/capture/1) once all are done");
  tool.app
      .add_option("--fisheye", fisheye,
                  "or the virtual rig's fish-eye calibration camera, this many pixels square, "
                  "photographing the spot of the head the DMX side left on (--rig, --rig-state; -o)")
      ->check(CLI::Range(16, 8192));
  tool.app.add_option("--rig", rig_path, "with --fisheye: the heads (rf/rig/1) ...");
  tool.app.add_option("--rig-state", state_path, "... in this state (rf/rig-state/1)");
  tool.app.add_flag("--half", half, "write half floats (default: float)");
  tool.app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  return tool.run(argc, argv, [&] {
    if (fisheye > 0) {
      if (rig_path.empty() || state_path.empty() || out.empty())
        throw rf::UsageError("--fisheye", "needs --rig, --rig-state and -o");
      rf::write_exr(out, rf::fisheye_as_left(rig_path, state_path, fisheye), rf::PixelFormat::half);
      return;
    }
    const rf::Scene scene = rf::make_scene(scene_name);
    const bool per_direction = kernel_name == "set";
    std::map<std::string, rf::Kernel> kernels;  // by name or file, loaded once
    auto kernel_for = [&](const std::string& spec) -> const rf::Kernel& {
      auto it = kernels.find(spec);
      return it != kernels.end() ? it->second : kernels.emplace(spec, rf::load_kernel(spec)).first->second;
    };
    if (!per_direction) kernel_for(kernel_name);  // a bad kernel fails before any work
    const rf::Camera cam;
    const auto format = half ? rf::PixelFormat::half : rf::PixelFormat::float32;
    auto render_one = [&](const rf::Vec3& d, int the_id, const std::string& path, const std::string& spec) {
      if (d.z() < -1e-12)
        throw rf::Error("", "direction",
                        "theta " + std::to_string(rf::theta_of(d) * 180 / M_PI) + "° is below the horizon");
      const rf::Kernel& kernel = kernel_for(spec);
      rf::Image img = rf::render(scene, cam, kernel, d, opt);
      img.attrs = {{"scene", scene_name},
                   {"kernel", kernel.name},
                   {"theta_rad", rf::attr_number(rf::theta_of(d))},
                   {"phi_rad", rf::attr_number(rf::phi_of(d))},
                   {"convention", "rf-zup"}};
      if (the_id >= 0) img.attrs["id"] = std::to_string(the_id);
      rf::write_exr(path, img, format);
      analysis.store(path, img, format);
    };
    if (set_path.empty()) {
      if (theta_deg < 0 || out.empty()) throw rf::UsageError("", "give --theta-deg and -o, or --set");
      if (per_direction) throw rf::UsageError("--kernel", "\"set\" needs --set");
      render_one(rf::dir_from_theta_phi(theta_deg * M_PI / 180, phi_deg * M_PI / 180), -1, out, kernel_name);
      return;
    }
    const rf::DirectionSet set = rf::read_set(set_path);
    auto spec_of = [&](size_t i) {
      if (!per_direction) return kernel_name;
      if (set.kernels[i].empty())
        throw rf::Error(set_path, "directions[" + std::to_string(i) + "].kernel", "missing, and --kernel set needs it");
      return set.kernels[i];
    };
    if (id >= 0) {
      const size_t i = rf::index_of(set, id, set_path);
      const std::string path = !out.empty() ? out : rf::image_path(out_dir, id);
      rf::with_file(set_path, [&] { render_one(set.dirs[i], id, path, spec_of(i)); });
      return;
    }
    if (out_dir.empty()) throw rf::UsageError("", "--set without --id needs --out-dir");
    rf::Progress progress(tool.name(), "images", set.ids.size(), quiet);
    rf::json imgs = rf::json::array();
    for (size_t i = 0; i < set.ids.size(); ++i) {
      const std::string path = rf::image_path(out_dir, set.ids[i]);
      if (!rf::keep_existing_image(tool.name(), path, opt.width, opt.height))
        rf::with_file(set_path, [&] { render_one(set.dirs[i], set.ids[i], path, spec_of(i)); });
      imgs.push_back({{"id", set.ids[i]},
                      {"file", path},
                      {"theta_rad", rf::theta_of(set.dirs[i])},
                      {"phi_rad", rf::phi_of(set.dirs[i])}});
      if (per_direction) imgs.back()["kernel"] = spec_of(i);
      progress.update(i + 1);
    }
    if (!record.empty()) {
      rf::json doc{{"schema", rf::schema_id("capture")},
                   {"camera", "sim:" + scene_name},
                   {"kernel", per_direction ? "per direction" : kernel_for(kernel_name).name},
                   {"width", opt.width},
                   {"height", opt.height},
                   {"set", set_path},
                   {"images", imgs}};
      doc["producer"] = rf::producer(tool.name(), tool.args(), {set_path});
      rf::write_manifest(record, doc, "capture");
    }
  });
}
