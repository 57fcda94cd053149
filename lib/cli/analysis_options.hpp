// A capture step's options for storing each new image as the analysis sees it (field/analysis_cache.hpp), so that
// refine-next, given the same folder, region and box, reads it without decoding its EXR.
#pragma once
#include <CLI/CLI.hpp>

#include "field/analysis_cache.hpp"

namespace rf {

// --analysis-cache, --roi and --box, as refine-next takes them
void add_analysis_cache_options(CLI::App& app, AnalysisEntries& o);

}  // namespace rf
