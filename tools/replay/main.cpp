// replay: the replay camera. Captures a set's directions from a dense data set (ours, or an RTI .lp capture):
// each requested direction gets the image of the nearest recorded one, and the record says which was used.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/tool.hpp"
#include "rig/replay.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("replay", "Replay camera: answer each direction of a set with the nearest image of a dense data set.");
  std::string source, set_path, out_dir, record;
  int id = -1;
  tool.app.add_option("SOURCE", source, "dense data set: a folder with set.json and images/, or an RTI .lp file")
      ->required();
  tool.app.add_option("--set", set_path, "directions to capture (rf/set/1)")->required();
  tool.app.add_option("--id", id, "only this id");
  tool.app.add_option("--out-dir", out_dir, "write <dir>/<id>.exr (linear), skipping those already there")->required();
  tool.app.add_option("--record", record, "capture manifest (rf/capture/1) to write once all are done");
  bool strict = false;
  tool.app.add_flag("--strict", strict, ".lp: refuse what is otherwise a note (vectors not of unit length, lights just below "
                    "the horizon, a count that differs from the entries, missing images)");
  return tool.run(argc, argv, [&] {
    std::vector<std::string> notes;
    const rf::DenseSource src = rf::open_dense_source(source, &notes, strict);
    for (const auto& n : notes) std::fprintf(stderr, "%s: %s\n", tool.name().c_str(), n.c_str());
    const rf::DirectionSet set = rf::read_set(set_path);
    rf::json imgs = rf::json::array();
    int width = 0, height = 0;
    // an image already there is kept if it is complete and of the source's size (a first source image tells it)
    const rf::Image first = rf::read_source_image(src, 0);
    for (size_t i = 0; i < set.ids.size(); ++i) {
      if (id >= 0 && set.ids[i] != id) continue;
      const int k = rf::nearest(src, set.dirs[i]);
      const std::string path = out_dir + "/" + std::to_string(set.ids[i]) + ".exr";
      if (!rf::keep_existing_image(tool.name(), path, first.width, first.height)) {
        rf::Image img = rf::read_source_image(src, k);
        if (img.width != first.width || img.height != first.height)
          throw rf::Error(src.files[k], "", "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", the first image (" +
                                                src.files[0] + ") " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                                                ": a capture's images must all be one size");
        width = img.width, height = img.height;
        img.attrs["id"] = std::to_string(set.ids[i]);
        img.attrs["kernel"] = src.kernel;
        img.attrs["theta_rad"] = rf::attr_number(rf::theta_of(src.dirs[k]));
        img.attrs["phi_rad"] = rf::attr_number(rf::phi_of(src.dirs[k]));
        img.attrs["requested_theta_rad"] = rf::attr_number(rf::theta_of(set.dirs[i]));
        img.attrs["requested_phi_rad"] = rf::attr_number(rf::phi_of(set.dirs[i]));
        img.attrs["convention"] = src.convention;
        rf::write_exr(path, img, rf::PixelFormat::float32);
      }
      imgs.push_back({{"id", set.ids[i]}, {"file", path}, {"theta_rad", rf::theta_of(src.dirs[k])},
                      {"phi_rad", rf::phi_of(src.dirs[k])}, {"source_id", src.ids[k]},
                      {"angle_to_request_rad", rf::angle_between(src.dirs[k], set.dirs[i])}});
    }
    if (imgs.empty()) throw rf::Error(set_path, "directions", "has no id " + std::to_string(id));
    // a request answered from farther than the source's own spacing (the median angle from a recorded direction to
    // its nearest neighbour) gets an image of somewhere else: said in one line
    if (src.dirs.size() > 1) {
      std::vector<double> nn;
      for (size_t a = 0; a < src.dirs.size(); ++a) {
        double best = M_PI;
        for (size_t b = 0; b < src.dirs.size(); ++b)
          if (a != b) best = std::min(best, rf::angle_between(src.dirs[a], src.dirs[b]));
        nn.push_back(best);
      }
      std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
      const double spacing = nn[nn.size() / 2];
      int far = 0;
      double worst = 0;
      for (const auto& e : imgs)
        if (e["angle_to_request_rad"].get<double>() > spacing) ++far, worst = std::max(worst, e["angle_to_request_rad"].get<double>());
      if (far)
        std::fprintf(stderr, "replay: %s: %d of %zu requests are farther from the nearest recorded light than the source's "
                             "spacing (%.2f degrees), up to %.2f degrees: they were lit from elsewhere (the capture manifest says where; "
                             "the field still places them at the requested directions)\n",
                     source.c_str(), far, imgs.size(), spacing * 180 / M_PI, worst * 180 / M_PI);
    }
    if (record.empty()) return;
    if (width == 0) {  // every image was there already: the size from one of them
      const rf::Image one = rf::read_exr(imgs[0]["file"].get<std::string>());
      width = one.width, height = one.height;
    }
    rf::json doc{{"schema", rf::schema_id("capture")}, {"camera", "replay:" + source}, {"kernel", src.kernel},
                 {"width", width}, {"height", height}, {"set", set_path}, {"images", imgs}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {source, set_path});
    rf::write_manifest(record, doc, "capture");
  });
}
