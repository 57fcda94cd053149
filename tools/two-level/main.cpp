// two-level: combine a narrow-kernel field with wide-kernel records of its sparse directions (paper section 9).
//   two-level select SET --tri TRI [--rule paper|density] -o wide.json     which directions to record wide
//   two-level combine SET --tri TRI --wide wide.json ... --out-dir DIR -o combined.json
#include <cmath>
#include <filesystem>
#include <utility>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "field/field.hpp"
#include "light/kernel.hpp"
#include "mesh/triangulation_io.hpp"
#include "refine/two_level.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("two-level",
                "Two-level reflectance fields: choose the directions to record with the wide kernel, "
                "then combine the scaled wide images with the narrow field.");
  std::string set_path, tri_path, out, rule = "paper", wide_path, narrow_images = "images", wide_images, out_dir,
                                       scale_mode = "local", kernels = "narrow:4.286,wide";
  double threshold_deg = -1;
  auto* sel = tool.app.add_subcommand("select", "the directions to record with the wide kernel (rf/set/1)");
  auto* comb = tool.app.add_subcommand("combine", "scale the wide images and write the combined field");
  tool.app.require_subcommand(1);
  for (auto* c : {sel, comb}) {
    c->add_option("SET", set_path, "the final set (rf/set/1)")->required();
    c->add_option("--tri", tri_path, "its triangulation (rf/tri/1)")->required();
    c->add_option("-o,--output", out, "manifest to write")->required();
  }
  sel->add_option("--rule", rule,
                  "paper: S_0 directions farther than the threshold from every neighbour; density: "
                  "any direction whose nearest neighbour is farther than the threshold")
      ->check(CLI::IsMember({"paper", "density"}))
      ->capture_default_str();
  sel->add_option("--threshold-deg", threshold_deg, "paper: the isolation threshold (default 9)")
      ->check(CLI::Range(0.0, 180.0));
  sel->add_option("--kernels", kernels,
                  "density: kernels narrow to wide with the largest local spacing each may "
                  "sample, in degrees (the kernels' d50%)")
      ->capture_default_str();
  comb->add_option("--wide", wide_path, "the directions recorded with another kernel (from select)")->required();
  comb->add_option("--narrow-images", narrow_images, "folder of the narrow images")->capture_default_str();
  comb->add_option("--wide-images", wide_images, "folder of their images")->required();
  comb->add_option("--out-dir", out_dir, "folder for the combined field's images")->required();
  comb->add_option("--scale", scale_mode,
                   "local: each wide image to its own neighbourhood (the paper's); global: one "
                   "factor for all (the kernels' brightness ratio); none: as captured")
      ->check(CLI::IsMember({"local", "global", "none"}))
      ->capture_default_str();
  return tool.run(argc, argv, [&] {
    const rf::DirectionSet set = rf::read_set(set_path);
    const rf::Triangulation tri = rf::read_tri(tri_path);
    if (tri.ids != set.ids) throw rf::Error(tri_path, "", "is not the triangulation of " + set_path);
    if (sel->parsed()) {
      rf::DirectionSet wide;
      wide.convention = set.convention;
      wide.iteration = set.iteration;
      auto add = [&](int v, const std::string& kernel) {
        wide.ids.push_back(set.ids[v]), wide.dirs.push_back(set.dirs[v]);
        wide.kernels.push_back(kernel), wide.inserted.push_back(set.inserted[v]);
      };
      if (rule == "paper") {
        for (int v : rf::select_wide(tri, set, (threshold_deg > 0 ? threshold_deg : 9.0) * M_PI / 180)) add(v, "wide");
      } else {
        const auto ladder = rf::with_file("--kernels", [&] { return rf::parse_kernel_ladder(kernels); });
        for (const auto& k : ladder) rf::with_file("--kernels", [&] { rf::load_kernel(k.kernel); });  // each one exists
        const auto step = rf::kernel_by_density(tri, ladder);
        for (size_t v = 0; v < step.size(); ++v)
          if (step[v] > 0) add(static_cast<int>(v), ladder[step[v]].kernel);
      }
      rf::json doc = rf::set_to_json(wide);
      doc["producer"] = rf::producer(tool.name(), tool.args(), {set_path, tri_path});
      rf::write_manifest(out, doc, "set");
      return;
    }
    const rf::DirectionSet wide = rf::read_set(wide_path);
    std::vector<char> is_wide(set.ids.size(), 0);
    std::vector<std::string> other_kernel(set.ids.size());
    for (size_t w = 0; w < wide.ids.size(); ++w) {
      auto it = std::find(set.ids.begin(), set.ids.end(), wide.ids[w]);
      if (it == set.ids.end())
        throw rf::Error(wide_path, "directions", "id " + std::to_string(wide.ids[w]) + " is not in " + set_path);
      is_wide[it - set.ids.begin()] = 1;
      other_kernel[it - set.ids.begin()] = wide.kernels[w].empty() ? "wide" : wide.kernels[w];
    }
    for (const auto& [name, dir] :
         {std::pair<std::string, std::string>{"narrow", narrow_images}, {"wide", wide_images}})
      if (std::filesystem::weakly_canonical(out_dir) == std::filesystem::weakly_canonical(dir))
        throw rf::UsageError(
            "--out-dir",
            "is the " + name + " images' folder; the combined images would overwrite the field they are made from");
    // Narrow pixel sums of every direction (for the scale of the wide images), then the combined images.
    std::vector<std::array<double, 3>> sums(set.ids.size());
    std::vector<rf::Image> narrow(set.ids.size());
    for (size_t i = 0; i < set.ids.size(); ++i) {
      narrow[i] = rf::read_field_image(rf::image_path(narrow_images, set.ids[i]), i ? &narrow[0] : nullptr);
      sums[i] = rf::pixel_sums(narrow[i]);
    }
    rf::DirectionSet combined = set;
    rf::json scales = rf::json::array();
    std::vector<rf::Image> wides(set.ids.size());
    std::vector<std::array<double, 3>> wide_sums(set.ids.size(), {0, 0, 0});
    for (size_t i = 0; i < set.ids.size(); ++i) {
      if (!is_wide[i]) continue;
      const std::string p = rf::image_path(wide_images, set.ids[i]);
      wides[i] = rf::read_field_image(p);
      if (wides[i].width != narrow[0].width || wides[i].height != narrow[0].height)
        throw rf::Error(p, "", "differs in size from the narrow images");
      wide_sums[i] = rf::pixel_sums(wides[i]);
    }
    const auto factor = rf::two_level_scales(tri, sums, wide_sums, is_wide, rf::parse_wide_scale(scale_mode));
    for (size_t i = 0; i < set.ids.size(); ++i) {
      rf::Image img = narrow[i];
      if (is_wide[i]) {
        rf::Image w = std::move(wides[i]);
        const std::array<double, 3>& s = factor[i];
        for (size_t k = 0; k < w.rgb.size(); ++k) w.rgb[k] = static_cast<float>(w.rgb[k] * s[k % 3]);
        img = std::move(w);
        scales.push_back({{"id", set.ids[i]}, {"scale", s}});
        combined.kernels[i] = other_kernel[i];
      }
      img.attrs["source_kernel"] = img.attrs["kernel"];
      img.attrs["kernel"] = "two-level";
      rf::write_exr(rf::image_path(out_dir, set.ids[i]), img, rf::PixelFormat::float32);
    }
    rf::json doc = rf::set_to_json(combined);
    doc["two_level"] = {{"wide", wide.ids.size()},
                        {"narrow", set.ids.size() - wide.ids.size()},
                        {"images", out_dir},
                        {"scales", scales}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {set_path, tri_path, wide_path});
    rf::write_manifest(out, doc, "set");
  });
}
