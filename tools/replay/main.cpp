// replay: the replay camera. Captures a set's directions from a dense data set (ours, or an RTI .lp capture), each
// source image used at most once per field, and files each image under the direction actually lit. `split` holds a
// reference out of the source; `snap` moves a set's directions onto the source directions that will answer them.

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "capture/replay.hpp"
#include "cli/analysis_options.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("replay",
                "Replay camera: answer each direction of a set with an image of a dense data set, each used once.");
  std::string source, set_path, out_dir, record, pool_path, out;
  int id = -1;
  bool strict = false;
  double fraction = 0.5;
  unsigned seed = 1;
  auto& app = tool.app;
  app.add_option("SOURCE", source, "dense data set: a folder with set.json and images/, or an RTI .lp file");
  app.add_option("--set", set_path, "directions to capture (rf/set/1)");
  app.add_option("--id", id, "only this id");
  app.add_option("--out-dir", out_dir, "write <dir>/<id>.exr (linear), skipping those already there");
  app.add_option("--record", record, "capture manifest (rf/capture/1) to write once all are done");
  rf::AnalysisEntries analysis;
  rf::add_analysis_cache_options(app, analysis);
  app.add_flag("--strict", strict,
               ".lp: refuse what is otherwise a note (vectors not of unit length, lights just below "
               "the horizon, a count that differs from the entries, missing images)");
  auto* split = app.add_subcommand(
      "split", "hold a reference out of the source: the reference set and the pool the field is captured from");
  split->add_option("SOURCE", source, "the dense data set")->required();
  split->add_option("--ref-fraction", fraction, "the part of the source held out as the reference (0: none)")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  split->add_option("--seed", seed, "the draw's seed")->capture_default_str();
  split->add_option("--pool", pool_path, "the rest: the directions the field may be captured from (rf/set/1)")
      ->required();
  split->add_option("-o,--output", out, "the reference set (rf/set/1)")->required();
  auto* snap =
      app.add_subcommand("snap", "move each direction of a set onto the nearest source direction not used yet");
  snap->add_option("SOURCE", source, "the dense data set")->required();
  snap->add_option("--set", set_path, "the directions asked for (rf/set/1)")->required();
  snap->add_option("--pool", pool_path, "answer only from these (replay split's pool)");
  snap->add_option("-o,--output", out, "the set as the camera lights it, each request kept beside its direction")
      ->required();
  for (auto* sub : {split, snap}) sub->add_flag("--strict", strict, "as for the capture");
  return tool.run(argc, argv, [&] {
    std::vector<std::string> notes;
    if (source.empty()) throw CLI::RequiredError("SOURCE");
    const rf::DenseSource src = rf::open_dense_source(source, &notes, strict);
    for (const auto& n : notes) std::fprintf(stderr, "%s: %s\n", tool.name().c_str(), n.c_str());
    if (split->parsed()) {
      const rf::SourceSplit sp = rf::split_source(src, fraction, seed, source);
      const rf::DirectionSet &pool = sp.pool, &reference = sp.reference;
      const rf::json split_doc{{"source", source},
                               {"ref_fraction", fraction},
                               {"seed", seed},
                               {"pool", pool.ids.size()},
                               {"reference", reference.ids.size()}};
      rf::json pool_doc = rf::set_to_json(pool), ref_doc = rf::set_to_json(reference);
      pool_doc["split"] = ref_doc["split"] = split_doc;
      pool_doc["producer"] = ref_doc["producer"] = rf::producer(tool.name(), tool.args(), {source});
      rf::write_all(
          {{pool_path, rf::manifest_text(pool_path, pool_doc, "set")}, {out, rf::manifest_text(out, ref_doc, "set")}});
      return;
    }
    if (set_path.empty()) throw CLI::RequiredError("--set");
    rf::json set_doc;
    const rf::DirectionSet set = rf::read_set(set_path, &set_doc);
    if (snap->parsed()) {
      std::vector<char> allowed;
      if (!pool_path.empty()) allowed = rf::pool_mask(src, rf::read_set(pool_path), pool_path);
      const rf::Snapped sn = rf::snap_set(src, set, allowed, set_path);
      if (sn.far)
        std::fprintf(stderr,
                     "replay: %s: %d of %zu requests moved farther than the source's spacing (%.2f degrees), up "
                     "to %.2f degrees\n",
                     source.c_str(), sn.far, set.ids.size(), sn.spacing_rad * 180 / M_PI, sn.worst_rad * 180 / M_PI);
      rf::json doc = rf::set_to_json(sn.set);
      for (const char* key : {"pattern", "refinement", "stopped"})
        if (set_doc.contains(key)) doc[key] = set_doc[key];
      std::vector<std::string> inputs{source, set_path};
      if (!pool_path.empty()) inputs.push_back(pool_path);
      doc["producer"] = rf::producer(tool.name(), tool.args(), inputs);
      rf::write_manifest(out, doc, "set");
      return;
    }
    if (out_dir.empty()) throw CLI::RequiredError("--out-dir");
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw rf::Error(out_dir, "", "cannot create the folder: " + ec.message());
    const std::vector<int> answer = rf::answer_requests(src, set, {}, set_path);
    rf::json imgs = rf::json::array();
    int width = 0, height = 0;
    // an image already there is kept if it is complete and of the source's size (a first source image tells it)
    const rf::Image first = rf::read_source_image(src, 0);
    int moved = 0;
    double worst = 0;
    for (size_t i = 0; i < set.ids.size(); ++i) {
      if (id >= 0 && set.ids[i] != id) continue;
      const int k = answer[i];
      const double off = rf::angle_between(src.dirs[k], set.dirs[i]);
      if (off > 1e-6) ++moved, worst = std::max(worst, off);
      const std::string path = rf::image_path(out_dir, set.ids[i]);
      if (!rf::keep_existing_image(tool.name(), path, first.width, first.height)) {
        const rf::Image img = rf::replayed_image(src, k, set.ids[i], set.dirs[i], first);
        width = img.width, height = img.height;
        rf::write_exr(path, img, rf::PixelFormat::float32);
        analysis.store(path, img, rf::PixelFormat::float32);
      }
      imgs.push_back({{"id", set.ids[i]},
                      {"file", path},
                      {"theta_rad", rf::theta_of(src.dirs[k])},
                      {"phi_rad", rf::phi_of(src.dirs[k])},
                      {"source_id", src.ids[k]},
                      {"angle_to_request_rad", off}});
    }
    if (imgs.empty()) throw rf::Error(set_path, "directions", "has no id " + std::to_string(id));
    // the field triangulates the set's directions: a request answered from elsewhere is an image placed where it was
    // not lit. Said in one line, with how far, beside the source's own spacing.
    if (moved) {
      const double spacing = rf::median_nearest_angle_rad(src.dirs);
      int far = 0;
      for (const auto& e : imgs) far += e["angle_to_request_rad"].get<double>() > spacing;
      std::fprintf(stderr,
                   "replay: %s: %d of %zu requests were lit from another direction, up to %.2f degrees away (%d "
                   "farther than the source's spacing, %.2f degrees): the capture manifest says where; `replay "
                   "snap` first makes the set the directions lit\n",
                   source.c_str(), moved, imgs.size(), worst * 180 / M_PI, far, spacing * 180 / M_PI);
    }
    if (record.empty()) return;
    if (width == 0) {  // every image was there already: the size from one of them
      const rf::Image one = rf::read_exr(imgs[0]["file"].get<std::string>());
      width = one.width, height = one.height;
    }
    rf::json doc{{"schema", rf::schema_id("capture")},
                 {"camera", "replay:" + source},
                 {"kernel", src.kernel},
                 {"width", width},
                 {"height", height},
                 {"set", set_path},
                 {"images", imgs}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {source, set_path});
    rf::write_manifest(record, doc, "capture");
  });
}
