// triangulate: the hemispherical hull of a direction set and a guardian below the horizon (paper Appendix A).
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "mesh/triangulation_io.hpp"
#include "sphere/direction_set.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("triangulate", "Triangulate a light-direction set: triangles, boundary, one-rings, circumcircles.");
  std::string in, out = "-";
  double min_sep_deg = 0.001;
  tool.app.add_option("SET", in, "set manifest (rf/set/1), - for stdin")->required();
  tool.app.add_option("-o,--output", out, "triangulation to write (rf/tri/1), - for stdout")->capture_default_str();
  tool.app.add_option("--min-separation-deg", min_sep_deg, "reject directions closer than this as near-duplicates")
      ->capture_default_str()
      ->check(rf::positive());
  return tool.run(argc, argv, [&] {
    const rf::DirectionSet set = rf::read_set(in);
    rf::TriangulateOptions opt;
    opt.min_separation_rad = min_sep_deg * M_PI / 180;
    const rf::Triangulation t = rf::with_file(in, [&] { return rf::triangulate(set.ids, set.dirs, opt); });
    rf::json doc = rf::tri_to_json(t, in);
    doc["producer"] = rf::producer(tool.name(), tool.args(), {in});
    rf::write_manifest(out, doc, "tri");
  });
}
