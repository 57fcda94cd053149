// fixed-pattern: N light directions on the upper hemisphere from charges at equilibrium (paper section 7).
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/manifest.hpp"
#include "sphere/direction_set.hpp"
#include "sphere/fixed_pattern.hpp"

int main(int argc, char** argv) {
  rf::Tool tool("fixed-pattern",
                "Evenly spread light directions on the upper hemisphere (virtual charges at equilibrium).");
  rf::PatternOptions opt;
  std::string mode = "hemisphere", kernel = "narrow", out = "-";
  tool.app.add_option("-n,--count", opt.count, "directions on the hemisphere (sphere mode: about this many)")
      ->required()
      ->check(CLI::Range(2, 1000000));
  tool.app
      .add_option("--mode", mode,
                  "hemisphere: exactly N, each charge mirrored below the horizon; sphere: the paper's, 2N "
                  "charges on the whole sphere, keep z >= 0 (the count varies); spiral: exactly N on the golden-angle "
                  "spiral, at once (no charges, no seed: for dense references, where the optimiser takes minutes)")
      ->check(CLI::IsMember({"hemisphere", "sphere", "spiral"}))
      ->capture_default_str();
  tool.app.add_option("--charges", opt.charges, "sphere mode: charges on the whole sphere (default 2N)")
      ->check(CLI::Range(2, 2000000));
  int ring_for = 0, ring_multiple = 1;
  tool.app
      .add_option("--horizon-ring", ring_for,
                  "also the ring that even charges of this many directions put half a row above the horizon (the "
                  "budget of an adaptive session; 0: none), after the N")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  tool.app.add_option("--ring-multiple", ring_multiple, "the ring's count rounded up to a multiple of this")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  tool.app.add_option("--seed", opt.seed, "pseudo-random start")->capture_default_str();
  tool.app.add_option("--kernel", kernel, "kernel recorded for every direction")->capture_default_str();
  tool.app.add_option("--max-iterations", opt.max_iterations, "optimiser iterations at most")->capture_default_str();
  tool.app.add_option("-o,--output", out, "set manifest to write (- = stdout)")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (ring_for > 0 && ring_for < opt.count)  // that ring would sit above the set's own lowest row
      throw rf::UsageError("--horizon-ring", "is " + std::to_string(ring_for) + ", fewer than the " +
                                                 std::to_string(opt.count) +
                                                 " directions: give the budget the set grows to (at least N), or 0");
    opt.mode = mode == "sphere"   ? rf::PatternMode::sphere
               : mode == "spiral" ? rf::PatternMode::spiral
                                  : rf::PatternMode::hemisphere;
    const rf::Pattern p = rf::fixed_pattern(opt);
    std::vector<rf::Vec3> dirs = p.directions;
    const std::vector<rf::Vec3> ring =
        ring_for > 0 ? rf::horizon_ring(ring_for, ring_multiple) : std::vector<rf::Vec3>{};
    dirs.insert(dirs.end(), ring.begin(), ring.end());
    rf::DirectionSet set;
    for (size_t i = 0; i < dirs.size(); ++i) {
      set.ids.push_back(static_cast<int>(i));
      set.dirs.push_back(dirs[i]);
      set.kernels.push_back(kernel);
      set.inserted.push_back(0);
    }
    rf::json doc = rf::set_to_json(set);
    doc["pattern"] = {{"mode", mode},
                      {"count", static_cast<int>(p.directions.size())},
                      {"min_nn_rad", p.min_nn_rad},
                      {"mean_nn_rad", p.mean_nn_rad}};
    if (opt.mode != rf::PatternMode::spiral)  // the charges' equilibrium
      doc["pattern"].update({{"charges", p.charges},
                             {"seed", opt.seed},
                             {"energy", p.energy},
                             {"iterations", p.iterations},
                             {"max_force", p.max_force}});
    if (!ring.empty())
      doc["pattern"]["horizon_ring"] = {
          {"for", ring_for}, {"count", static_cast<int>(ring.size())}, {"z", ring[0].z()}};
    doc["producer"] = rf::producer(tool.name(), tool.args(), {});
    rf::write_manifest(out, doc, "set");
  });
}
