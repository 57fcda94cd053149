// lp-import: an RTI capture (an .lp file and its photographs) as one of the toolkit's dense sets: set.json (the
// lights as read, convention rti-lp), images/<id>.exr (linear), and SOURCE.txt (where each image came from), so
// that every tool and pipeline (replay, triangulate, weights, sse-eval) works on it.
#include <cstdio>
#include <filesystem>

#include "capture/replay.hpp"
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("lp-import",
                "Turn an RTI capture (.lp and its images) into a dense set folder: set.json, images/, SOURCE.txt.");
  std::string lp, out_dir;
  bool strict = false;
  tool.app.add_option("LP", lp, "the capture's .lp file")->required();
  tool.app.add_option("-o,--out-dir", out_dir, "the folder to write (set.json, images/<id>.exr, SOURCE.txt)")
      ->required();
  tool.app.add_flag("--strict", strict, "refuse what is otherwise a note (see replay --help)");
  return tool.run(argc, argv, [&] {
    std::vector<std::string> notes;
    const rf::DenseSource src = rf::open_dense_source(lp, &notes, strict);
    for (const auto& n : notes) std::fprintf(stderr, "%s: %s\n", tool.name().c_str(), n.c_str());
    std::error_code ec;
    std::filesystem::create_directories(out_dir + "/images", ec);
    if (ec) throw rf::Error(out_dir, "", "cannot create the folder: " + ec.message());
    rf::DirectionSet set;
    set.convention = "rti-lp";
    std::string source = "Imported by lp-import from " + lp + " (" + std::to_string(src.ids.size()) +
                         " lights; images decoded to linear light: 8-bit through the sRGB curve, 16-bit as 0-65535 "
                         "for 0-1, OpenEXR as it is).\nid  direction (x, y, z; the .lp's frame)  file\n";
    // Every image checked before any is written (a second decode), so that bad input leaves a folder imported
    // before as it was: one size for all, and not all black.
    int width = 0, height = 0;
    bool lit = false;
    for (size_t i = 0; i < src.ids.size(); ++i) {
      const rf::Image img = rf::read_source_image(src, static_cast<int>(i));
      for (float v : img.rgb) lit = lit || v != 0;
      if (i == 0) width = img.width, height = img.height;
      if (img.width != width || img.height != height)
        throw rf::Error(src.files[i], "",
                        "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", the first image (" +
                            src.files[0] + ") " + std::to_string(width) + "x" + std::to_string(height) +
                            ": a capture's images must all be one size");
    }
    if (!lit)
      throw rf::Error(lp, "",
                      "every image of the capture is black: nothing was recorded (look at the exposure, or the files)");
    for (size_t i = 0; i < src.ids.size(); ++i) {
      rf::Image img = rf::read_source_image(src, static_cast<int>(i));
      img.attrs["id"] = std::to_string(src.ids[i]);
      img.attrs["kernel"] = src.kernel;
      img.attrs["theta_rad"] = rf::attr_number(rf::theta_of(src.dirs[i]));
      img.attrs["phi_rad"] = rf::attr_number(rf::phi_of(src.dirs[i]));
      img.attrs["convention"] = src.convention;
      img.attrs["source"] = src.files[i];
      rf::write_exr(rf::image_path(out_dir + "/images", src.ids[i]), img, rf::PixelFormat::float32);
      set.ids.push_back(src.ids[i]);
      set.dirs.push_back(src.dirs[i]);
      set.kernels.push_back(src.kernel);
      set.inserted.push_back(0);
      char line[96];
      std::snprintf(line, sizeof line, "%d  %.9f %.9f %.9f  ", src.ids[i], src.dirs[i].x(), src.dirs[i].y(),
                    src.dirs[i].z());
      source += line + src.files[i] + "\n";
    }
    rf::json doc = rf::set_to_json(set);
    doc["producer"] = rf::producer(tool.name(), tool.args(), {lp});
    // the images first, the set (what makes the folder a dense set) last
    rf::write_all({{out_dir + "/SOURCE.txt", source},
                   {out_dir + "/set.json", rf::manifest_text(out_dir + "/set.json", doc, "set")}});
  });
}
