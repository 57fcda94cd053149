// refine-next: analyse S_j and its images, and choose S_j+1 (paper section 8.2).
#include <cmath>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "image/exr.hpp"
#include "light/target.hpp"
#include "mesh/locate.hpp"
#include "mesh/triangulation_io.hpp"
#include "refine/refine.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("refine-next", "One adaptive iteration: each direction's error, the worst triangles, the next set.");
  std::string set_path, tri_path, out, errors_path, inner_out, cache_path, stats_path, history_path;
  rf::RefineOptions opt;
  double min_radius_deg = 2;
  std::string measure = rf::error_measure_name(opt.measure), scheme = rf::scheme_name(opt.scheme);
  std::vector<std::string> light_paths;
  std::string light_proj = "latlong";
  std::vector<double> light_rotate_deg{0};
  std::vector<int> roi_v;
  tool.app.add_option("SET", set_path, "the current set S_j (rf/set/1)")->required();
  tool.app.add_option("--tri", tri_path, "its triangulation (rf/tri/1)")->required();
  tool.app.add_option("--images", opt.images, "folder of the images, <id>.exr")->capture_default_str();
  tool.app.add_option("-o,--output", out, "the next set S_j+1, written last (rf/set/1)")->required();
  tool.app.add_option("--errors", errors_path, "per-direction and per-triangle errors and the choices (rf/errors/1)")
      ->required();
  tool.app.add_option("--inner", inner_out, "inner products of this iteration, for the next (rf/inner/1)");
  tool.app.add_option("--cache", cache_path, "inner products of the previous iteration (reused when present)");
  tool.app.add_option("--stats", stats_path,
                      "what the caches saved this run: pairs computed and reused, images read "
                      "and from the analysis cache (rf/refine-stats/1)");
  std::string explore = "0";
  tool.app
      .add_option("--explore", explore,
                  "of the m, this many go first to the largest triangles (solid angle, or the light's energy) "
                  "above --min-radius-deg, whatever their error; auto: m/4 at first, then one more or one fewer "
                  "(1 to m/2) as the previous iteration's explored insertions found more or less than its ranked "
                  "ones (each its leave-one-out error now, times its triangle's weight to the ranking's power)")
      ->capture_default_str()
      ->check(rf::count_or_auto(100000));
  tool.app.add_option("-m", opt.m, "directions added per iteration")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  tool.app.add_option("--min-radius-deg", min_radius_deg, "do not refine triangles with a smaller circumradius")
      ->check(CLI::Range(0.0, 90.0))
      ->capture_default_str();
  tool.app.add_option("--tolerance", opt.tolerance, "triangles whose relative error is below this are done")
      ->check(rf::non_negative())
      ->capture_default_str();
  tool.app.add_option("--budget", opt.budget, "images at most (0: no limit)")->capture_default_str();
  tool.app
      .add_option("--plateau", opt.plateau,
                  "stop when the field's estimated relative error (errors.json) falls by less than this fraction ...")
      ->capture_default_str();
  tool.app.add_option("--patience", opt.patience, "... in this many iterations in a row")->capture_default_str();
  tool.app
      .add_option("--error", measure,
                  "direction error: loo (leave-one-out: the interpolation's own prediction from the others), "
                  "loo-area / loo-area2 (a triangle's corners' sum times its solid angle / squared), loo-fit (a "
                  "triangle's error as fitted to what the session's earlier insertions found; needs --history), "
                  "projection (the paper's Eq. 7)")
      ->capture_default_str()
      ->check(CLI::IsMember({"loo", "loo-area", "loo-area2", "loo-fit", "projection"}));
  tool.app.add_option("--history", history_path,
                      "loo-fit: the previous iteration's errors.json (its fit rows and insertions); every iteration "
                      "after the first needs it");
  tool.app.add_option("--scheme", scheme, "the interpolation leave-one-out predicts with: solid-angle or planar")
      ->capture_default_str()
      ->check(CLI::IsMember({"solid-angle", "planar"}));
  tool.app.add_option("--light", light_paths,
                      "the environment maps the field will be relit in, when known (OpenEXR): with loo-area2, a "
                      "triangle's corners' sum times the square of the lights' energy over it, each light relative "
                      "to its own estimated relit error");
  tool.app.add_option("--light-projection", light_proj, "their projection: latlong, angular, fisheye")
      ->capture_default_str()
      ->check(CLI::IsMember({"latlong", "angular", "fisheye"}));
  tool.app
      .add_option("--light-rotate-deg", light_rotate_deg,
                  "the lights turned about the vertical axis: each map at each of these angles (spaces or commas)")
      ->delimiter(',')
      ->capture_default_str();
  std::string pool_path;
  tool.app.add_option(
      "--pool", pool_path,
      "a replay source's pool (replay split): each new direction is the unused source direction nearest "
      "the circumcentre, inside the triangle's circumcircle");
  tool.app.add_option("--analysis-cache", opt.analysis_cache,
                      "keep the images as the analysis sees them (cropped, box-filtered, raw floats) in this folder, "
                      "each entry used only while its image file is unchanged");
  tool.app.add_option("--roi", roi_v, "X,Y,W,H region analysed")->delimiter(',')->expected(4);
  tool.app.add_option("--box", opt.box, "average k x k boxes first")->capture_default_str()->check(CLI::Range(1, 64));
  return tool.run(argc, argv, [&] {
    rf::set_exr_threads(0);  // the library reads files in parallel, each on one thread
    opt.min_radius_rad = min_radius_deg * M_PI / 180;
    opt.explore_auto = explore == "auto";
    if (!opt.explore_auto) opt.explore = std::stoi(explore);
    opt.measure = rf::parse_error_measure(measure);
    opt.scheme = rf::parse_scheme(scheme);
    if (roi_v.size() == 4) opt.roi = {roi_v[0], roi_v[1], roi_v[2], roi_v[3]};
    rf::json set_doc;
    const rf::DirectionSet set = rf::read_set(set_path, &set_doc);
    std::vector<std::string> inputs{set_path, tri_path};
    if (set_doc.contains("stopped"))  // the session has ended: the set carries on unchanged
      return rf::write_all(rf::stopped_outputs(set_doc, {set_path, tri_path, cache_path, errors_path, inner_out, out},
                                               rf::producer(tool.name(), tool.args(), inputs)));
    const rf::Triangulation tri = rf::read_tri(tri_path);
    if (!pool_path.empty()) {
      opt.from_pool = true;
      opt.pool = rf::read_pool(pool_path);
      inputs.push_back(pool_path);
    }
    rf::json light;  // what the set records: the light, or the lights in order (each map at each angle)
    if (!light_paths.empty()) {
      if (opt.measure != rf::ErrorMeasure::loo_area2)
        throw rf::Error(light_paths[0], "", "a target light weights loo-area2; give --error loo-area2");
      std::vector<double> rotate_rad;
      for (double deg : light_rotate_deg) rotate_rad.push_back(deg * M_PI / 180);
      opt.lights = rf::lights_per_triangle(rf::Locator(tri), light_paths, rotate_rad, rf::parse_projection(light_proj));
      for (const std::string& path : light_paths) {
        for (double rad : rotate_rad)
          light.push_back({{"file", path}, {"projection", light_proj}, {"rotate_rad", rad}});
        inputs.push_back(path);
      }
      if (light.size() == 1) light = light[0];
    }
    if (!history_path.empty() && opt.measure != rf::ErrorMeasure::loo_fit)
      throw rf::UsageError("--history", "is for --error loo-fit only (the other measures need no history)");
    if (opt.measure == rf::ErrorMeasure::loo_fit && set.iteration > 0) {
      if (history_path.empty())
        throw rf::Error(set_path, "",
                        "is iteration " + std::to_string(set.iteration) +
                            "; --error loo-fit needs --history, the previous iteration's errors.json");
      opt.history = rf::read_history(history_path, set.iteration);
      inputs.push_back(history_path);
    }
    // what the inner products were computed from: a cache of other images (folder, size, crop, filter) is not used
    const rf::json config = rf::inner_products_of(opt, set.ids.at(0));
    rf::InnerProducts cache, inner;
    if (!cache_path.empty() && rf::file_exists(cache_path)) {
      cache = rf::read_inner_cache(cache_path, config, tool.name());
      inputs.push_back(cache_path);
    }
    // the previous iteration's estimate and plateau count (the plateau rule) and explore auto's record, in this set
    const rf::PreviousAnalysis prev = rf::previous_analysis(set_doc);
    if (opt.explore_auto) opt.exploration = prev.exploration;
    set_doc = rf::json();  // read: the documents written below reuse its memory
    const rf::RefineResult r = rf::with_file(
        set_path, [&] { return rf::refine(set, tri, opt, cache, inner, prev.estimate, prev.plateau_count); });
    rf::json errors = rf::errors_to_json(r, tri, opt.measure, opt.explore_auto);
    errors["set"] = set_path, errors["triangulation"] = tri_path, errors["iteration"] = set.iteration;
    errors["producer"] = rf::producer(tool.name(), tool.args(), inputs);
    // all three or none: errors and inner products first, the next set (the make target) last
    std::vector<std::pair<std::string, std::string>> files{
        {errors_path, rf::manifest_text(errors_path, errors, "errors")}};
    errors = rf::json();  // its text is all that is left to write: the next documents reuse its memory
    if (!inner_out.empty())
      files.emplace_back(inner_out, rf::manifest_text(inner_out, rf::inner_to_json(inner, config), "inner"));
    rf::json next = rf::next_set_json(r, opt.measure, opt.explore_auto, light);
    next["producer"] = rf::producer(tool.name(), tool.args(), inputs);
    files.emplace_back(out, rf::manifest_text(out, next, "set"));
    rf::write_all(files);
    if (!stats_path.empty()) rf::write_manifest(stats_path, rf::refine_stats_json(r, set.ids.size()), "refine-stats");
  });
}
