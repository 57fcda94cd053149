// weights: relighting weights k_i for a target light (paper Eq. 4), or interpolation weights at query directions.
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "image/exr.hpp"
#include "light/rbf.hpp"
#include "light/target.hpp"
#include "mesh/triangulation_io.hpp"
#include "sphere/direction_set.hpp"

namespace {

rf::json rgb(const rf::Rgb& v) { return rf::json::array({v[0], v[1], v[2]}); }

}  // namespace

int main(int argc, char** argv) {
  rf::Tool tool("weights",
                "Relighting weights k_i = integral of L lambda_i (Eq. 4) for an environment map or "
                "directional lights; or lambda at query directions (Eq. 11-13).");
  std::string tri_path, map_path, lights_path, at_path, out = "-", scheme_s = "solid-angle", proj_s = "latlong";
  std::vector<double> at_deg, centre;
  double rotate_deg = 0, scale = 1, radius = -1;
  tool.app.add_option("TRI", tri_path, "triangulation (rf/tri/1)")->required();
  auto* g_map = tool.app.add_option("--map", map_path, "environment map (OpenEXR)");
  auto* g_lights = tool.app.add_option("--lights", lights_path, "directional lights (rf/lights/1)");
  auto* g_at = tool.app.add_option("--at", at_path, "query directions (rf/set/1): write lambda (rf/lambda/1)");
  auto* g_atd =
      tool.app.add_option("--at-deg", at_deg, "one query direction THETA,PHI in degrees")->delimiter(',')->expected(2);
  tool.app.add_option("--projection", proj_s, "map projection: latlong, angular (light probe), fisheye")
      ->check(CLI::IsMember({"latlong", "angular", "fisheye"}))
      ->capture_default_str();
  tool.app.add_option("--rotate-deg", rotate_deg, "turn the light about the vertical axis")->capture_default_str();
  tool.app.add_option("--scale", scale, "intensity scale")->capture_default_str();
  tool.app.add_option("--fisheye-centre", centre, "fisheye: centre X,Y in pixels (default: image centre)")
      ->delimiter(',')
      ->expected(2);
  tool.app
      .add_option("--fisheye-radius", radius,
                  "fisheye: pixels from the centre to 90 degrees (default: half "
                  "the shorter side)")
      ->check(rf::positive());
  tool.app.add_option("--scheme", scheme_s, "solid-angle (the paper's Eq. 11) or planar (exactly continuous)")
      ->check(CLI::IsMember({"solid-angle", "planar"}))
      ->capture_default_str();
  std::string rbf_path;
  tool.app.add_option("--rbf", rbf_path,
                      "interpolate with the RBF scheme-fit fitted to this field (rf/scheme/1) in "
                      "place of --scheme");
  tool.app.add_option("-o,--output", out, "manifest to write, - for stdout")->capture_default_str();
  bool quiet = false;
  tool.app.add_flag("-q,--quiet", quiet,
                    "no note on the light from below the horizon (it is in the manifest's totals)");
  g_map->excludes(g_lights)->excludes(g_at)->excludes(g_atd);
  g_lights->excludes(g_at)->excludes(g_atd);
  g_at->excludes(g_atd);
  return tool.run(argc, argv, [&] {
    if (map_path.empty() && lights_path.empty() && at_path.empty() && at_deg.empty())
      throw rf::UsageError("", "give one of --map, --lights, --at or --at-deg");
    const rf::Scheme scheme = rf::parse_scheme(scheme_s);
    const rf::Triangulation t = rf::read_tri(tri_path);
    const rf::Locator loc(t);
    rf::json doc;
    std::vector<std::string> inputs{tri_path};
    std::optional<rf::RbfModel> rbf;
    if (!rbf_path.empty()) {
      rbf.emplace(rf::read_rbf(rbf_path, t));
      scheme_s = "rbf";
      doc["rbf"] = rf::rbf_record(rbf_path, *rbf);
      inputs.push_back(rbf_path);
    }
    if (!at_path.empty() || !at_deg.empty()) {
      std::vector<rf::Vec3> dirs;
      std::vector<int> ids;
      if (!at_path.empty()) {
        const rf::DirectionSet q = rf::read_set(at_path);
        dirs = q.dirs, ids = q.ids;
        inputs.push_back(at_path);
      } else {
        dirs.push_back(rf::dir_from_theta_phi(at_deg[0] * M_PI / 180, at_deg[1] * M_PI / 180));
      }
      doc.update(rf::lambda_document(loc, scheme, rbf ? &*rbf : nullptr, dirs, ids));
      doc["triangulation"] = tri_path;
      doc["scheme"] = scheme_s;
      doc["producer"] = rf::producer(tool.name(), tool.args(), inputs);
      rf::write_manifest(out, doc, "lambda");
      return;
    }
    rf::LightWeights lw;
    std::string light_file;
    if (!map_path.empty()) {
      rf::set_exr_threads(rf::thread_count());
      const rf::Image map = rf::read_exr(map_path);
      rf::check_finite(map, map_path);
      rf::MapLight how;
      how.projection = rf::parse_projection(proj_s);
      how.rotate_rad = rotate_deg * M_PI / 180;
      how.scale = scale;
      if (centre.size() == 2) how.lens.cx = centre[0], how.lens.cy = centre[1];
      how.lens.radius = radius;
      lw = rf::with_file(map_path, [&] {
        return rbf ? rf::rbf_weights_for_map(*rbf, map, how) : rf::weights_for_map(loc, scheme, map, how);
      });
      doc["light"] = {{"kind", "map"},  {"file", map_path},   {"projection", proj_s}, {"rotate_rad", how.rotate_rad},
                      {"scale", scale}, {"width", map.width}, {"height", map.height}};
      light_file = map_path;
    } else {
      const std::vector<rf::DirectionalLight> lights = rf::read_lights(lights_path, rotate_deg * M_PI / 180, scale);
      lw = rbf ? rf::rbf_weights_for_lights(*rbf, lights) : rf::weights_for_lights(loc, scheme, lights);
      doc["light"] = {
          {"kind", "lights"}, {"file", lights_path}, {"rotate_rad", rotate_deg * M_PI / 180}, {"scale", scale}};
      light_file = lights_path;
    }
    inputs.push_back(light_file);
    rf::json ws = rf::json::array();
    rf::Rgb sum{{0, 0, 0}}, frac;
    for (size_t i = 0; i < t.ids.size(); ++i) {
      ws.push_back({{"id", t.ids[i]}, {"k", rgb(lw.k[i])}});
      for (int c = 0; c < 3; ++c) sum[c] += lw.k[i][c];
    }
    for (int c = 0; c < 3; ++c) {
      const double all = lw.upper[c] + lw.dropped[c];
      frac[c] = all != 0 ? lw.dropped[c] / all : 0;
    }
    doc["schema"] = rf::schema_id("weights");
    doc["triangulation"] = tri_path;
    doc["scheme"] = scheme_s;
    doc["weights"] = ws;
    doc["totals"] = {{"upper", rgb(lw.upper)},
                     {"sum_k", rgb(sum)},
                     {"dropped", rgb(lw.dropped)},
                     {"dropped_fraction", rgb(frac)},
                     {"solid_angle_upper_sr", lw.solid_angle_upper},
                     {"samples", lw.texels}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), inputs);
    rf::write_manifest(out, doc, "weights");
    const double worst = std::max({frac[0], frac[1], frac[2]});
    if (worst > 0 && !quiet) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "%.1f%% of the light comes from below the horizon and is dropped", 100 * worst);
      std::fprintf(stderr, "weights: %s: %s\n", light_file.c_str(), msg);
    }
  });
}
