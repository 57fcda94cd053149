#include "cli/analysis_options.hpp"

#include <vector>

namespace rf {

void add_analysis_cache_options(CLI::App& app, AnalysisEntries& o) {
  app.add_option("--analysis-cache", o.dir,
                 "store each new image as refine-next's analysis sees it in this folder (refine-next's "
                 "--analysis-cache, with its --roi and --box), so that refine-next does not decode it again");
  app.add_option_function<std::vector<int>>(
         "--roi",
         [&o](const std::vector<int>& v) {
           o.roi = {v[0], v[1], v[2], v[3]};
         },
         "X,Y,W,H: the region refine-next analyses (default: the whole image)")
      ->delimiter(',')
      ->expected(4);
  app.add_option("--box", o.box, "refine-next's --box")->capture_default_str()->check(CLI::Range(1, 64));
}

}  // namespace rf
