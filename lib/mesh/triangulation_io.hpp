// rf/tri/1 manifests: a Triangulation as JSON, self-contained (vertex directions included).
#pragma once
#include <string>

#include "core/manifest.hpp"
#include "mesh/triangulation.hpp"

namespace rf {

json tri_to_json(const Triangulation& t, const std::string& set_path);
// Reads and validates; checks that every id referred to exists. Errors name the file and the field.
Triangulation read_tri(const std::string& path);

}  // namespace rf
