// lp-export: an .lp file (HP/RTIBuilder) for a captured set, so RTI tools can fit PTM/HSH to our captures.
#include "core/files.hpp"
#include "core/tool.hpp"
#include "rig/replay.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("lp-export", "Write an RTI .lp light file (count, then \"file x y z\") for a set and its images.");
  std::string set_path, images = "images", ext = "exr", out = "-";
  tool.app.add_option("SET", set_path, "directions (rf/set/1)")->required();
  tool.app.add_option("--images", images, "image folder as the .lp should name it")->capture_default_str();
  tool.app.add_option("--ext", ext, "image file extension")->capture_default_str();
  tool.app.add_option("-o,--output", out, ".lp file to write, - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    const rf::DirectionSet set = rf::read_set(set_path);
    std::vector<rf::LpEntry> entries;
    for (size_t i = 0; i < set.ids.size(); ++i)
      entries.push_back({images + "/" + std::to_string(set.ids[i]) + "." + ext, set.dirs[i]});
    rf::write_text(out, rf::lp_text(entries));
  });
}
