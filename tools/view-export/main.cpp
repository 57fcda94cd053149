// view-export: a reflectance field (or several) down-sampled for the browser viewer: one folder with the page,
// view.json (rf/view/1: directions, triangles, boundary) and raw float32 images and maps it loads.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "mesh/triangulation_io.hpp"

namespace {

void write_floats(const std::string& path, const std::vector<float>& v) {
  rf::write_parts(path, {{reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)}});
}

std::string copy_file(const std::string& from, const std::string& to) {
  const std::string text = rf::read_text(from);
  rf::write_text(to, text);
  return to;
}

}  // namespace

int main(int argc, char** argv) {
  rf::Tool tool("view-export", "Export fields and environment maps for the browser viewer (WebGL relighting).");
  std::vector<std::string> fields, maps;
  std::string out_dir;
  int max_size = 64, map_width = 128;
  tool.app.add_option("--field", fields, "NAME=TRI[:IMAGES]: a field (triangulation, image folder; default images)")
      ->required();
  tool.app.add_option("--map", maps, "an environment map (latlong OpenEXR), down-sampled for the page");
  tool.app.add_option("--max-size", max_size, "images are box-filtered to at most this many pixels across")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  tool.app.add_option("--map-width", map_width, "maps are box-filtered to about this width")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  tool.app.add_option("--out-dir", out_dir, "folder to write (the page, view.json, data/)")->required();
  return tool.run(argc, argv, [&] {
    rf::json doc{{"schema", "rf/view/1"}, {"fields", rf::json::array()}, {"maps", rf::json::array()}};
    std::vector<std::string> inputs;
    int width = 0, height = 0;
    std::error_code ec;
    std::filesystem::create_directories(out_dir + "/data", ec);
    if (ec) throw rf::Error(out_dir, "", "cannot create the folder: " + ec.message());
    for (const std::string& spec : fields) {
      const auto eq = spec.find('=');
      if (eq == std::string::npos || eq == 0)
        throw rf::UsageError("--field", "\"" + spec + "\" is not NAME=TRI[:IMAGES]");
      const std::string name = spec.substr(0, eq), rest = spec.substr(eq + 1);
      const auto colon = rest.find(':');
      const std::string tri_path = rest.substr(0, colon),
                        images = colon == std::string::npos ? "images" : rest.substr(colon + 1);
      const rf::Triangulation t = rf::read_tri(tri_path);
      inputs.push_back(tri_path);
      std::vector<float> data;
      rf::Image first;
      for (size_t v = 0; v < t.ids.size(); ++v) {
        const std::string path = rf::image_path(images, t.ids[v]);
        rf::Image img = rf::read_field_image(path, v ? &first : nullptr);
        if (v == 0) first = img;
        const int f = std::max(1, static_cast<int>(std::ceil(std::max(img.width, img.height) / double(max_size))));
        const rf::Image small = f > 1 ? rf::crop_and_box(img, {}, f, path) : img;
        if (width == 0) width = small.width, height = small.height;
        if (small.width != width || small.height != height)
          throw rf::Error(path, "",
                          "down-sampled to " + std::to_string(small.width) + "x" + std::to_string(small.height) +
                              ", but the first field's images are " + std::to_string(width) + "x" +
                              std::to_string(height) + ": export fields of one camera together");
        data.insert(data.end(), small.rgb.begin(), small.rgb.end());
      }
      rf::json verts = rf::json::array(), tris = rf::json::array();
      for (const auto& d : t.dirs) verts.push_back({d.x(), d.y(), d.z()});
      for (const auto& tr : t.tris) tris.push_back({tr[0], tr[1], tr[2]});
      const std::string file = "data/field-" + std::to_string(doc["fields"].size()) + ".f32";
      write_floats(out_dir + "/" + file, data);
      doc["fields"].push_back({{"name", name},
                               {"ids", t.ids},
                               {"dirs", verts},
                               {"triangles", tris},
                               {"boundary", t.boundary},
                               {"data", file}});
    }
    doc["width"] = width, doc["height"] = height;
    for (const std::string& m : maps) {
      const rf::Image map = rf::read_exr(m);
      rf::check_finite(map, m);
      if (map.width != 2 * map.height) throw rf::Error(m, "", "is not a latlong map (width must be twice the height)");
      const int f = std::max(1, map.width / map_width);
      rf::Image small = f > 1 ? rf::crop_and_box(map, {}, f, m) : map;
      small.attrs.clear();
      std::string name = m.substr(m.find_last_of('/') + 1);
      if (const auto dot = name.find_last_of('.'); dot != std::string::npos) name.resize(dot);
      const std::string file = "data/map-" + std::to_string(doc["maps"].size());
      write_floats(out_dir + "/" + file + ".f32", small.rgb);
      rf::write_exr(out_dir + "/" + file + ".exr", small, rf::PixelFormat::float32);  // what the page relights with
      doc["maps"].push_back({{"name", name},
                             {"width", small.width},
                             {"height", small.height},
                             {"data", file + ".f32"},
                             {"exr", file + ".exr"}});
      inputs.push_back(m);
    }
    // the page: beside the source tree's bin/, or where make install put it
    std::string web = rf::exe_dir() + "/../tools/view-export/web";
    if (!rf::file_exists(web + "/index.html")) web = rf::exe_dir() + "/../share/rf/tools/view-export/web";
    for (const char* f : {"index.html", "viewer.js"}) copy_file(web + "/" + f, out_dir + "/" + f);
    doc["producer"] = rf::producer(tool.name(), tool.args(), inputs);
    rf::write_manifest(out_dir + "/view.json", doc, "view");
  });
}
