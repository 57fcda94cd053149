// lp-export: an .lp file (HP/RTIBuilder) for a captured set, so RTI tools can fit PTM/HSH to our captures. From a
// capture manifest, the directions actually lit (a replay camera's nearest recorded ones) and its image files.
#include "capture/replay.hpp"
#include "cli/tool.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("lp-export",
                "Write an RTI .lp light file (count, then \"file x y z\") for a set or a capture and its images.");
  std::string in, images = "images", ext = "exr", out = "-";
  tool.app.add_option("SET", in, "directions (rf/set/1), or a capture manifest (rf/capture/1: the directions lit)")
      ->required();
  tool.app.add_option("--images", images, "a set's image folder as the .lp should name it")->capture_default_str();
  tool.app.add_option("--ext", ext, "a set's image file extension")->capture_default_str();
  tool.app.add_option("-o,--output", out, ".lp file to write, - for stdout")->capture_default_str();
  return tool.run(argc, argv, [&] {
    std::string kind;
    const rf::json doc = rf::read_manifest(in, {"set", "capture"}, &kind);
    std::vector<rf::LpEntry> entries;
    if (kind == "capture") {
      for (const auto& e : doc["images"])
        entries.push_back({e["file"].get<std::string>(), rf::dir_from_theta_phi(e["theta_rad"], e["phi_rad"])});
    } else {
      const rf::DirectionSet set = rf::read_set(in);
      for (size_t i = 0; i < set.ids.size(); ++i)
        entries.push_back({images + "/" + std::to_string(set.ids[i]) + "." + ext, set.dirs[i]});
    }
    rf::write_text(out, rf::lp_text(entries));
  });
}
