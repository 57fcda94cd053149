// JSON manifests: every manifest names its schema ("rf/<kind>/1") and is validated against
// schemas/<kind>.schema.json (valijson) when read and before it is written.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rf {

using json = nlohmann::json;

// Folder holding the *.schema.json files: $RF_SCHEMA_DIR, else <binary>/../schemas, else <binary>/../share/rf/schemas.
std::string schema_dir();
// The folder of the running executable (bin/ in a build): data beside it are found from here.
std::string exe_dir();

// "rf/<kind>/1"
std::string schema_id(const std::string& kind);

// Throws rf::Error(field = JSON path of the first violation) if doc does not satisfy the kind's schema.
void validate(const json& doc, const std::string& kind);

// Parses `path` ("-" = stdin), checks it names one of the accepted kinds and validates it.
// Returns the document; `kind_out` (if given) receives the kind found.
json read_manifest(const std::string& path, const std::vector<std::string>& kinds, std::string* kind_out = nullptr);
inline json read_manifest(const std::string& path, const std::string& kind) {
  return read_manifest(path, std::vector<std::string>{kind});
}

// Validates and writes atomically ("-" = stdout), one value per line of indentation 1, newline at the end.
void write_manifest(const std::string& path, const json& doc, const std::string& kind);
// The text write_manifest writes (validated against kind; errors name path), for write_all.
std::string manifest_text(const std::string& path, const json& doc, const std::string& kind);

// The "producer" record every output manifest carries: tool, version, arguments, input files.
json producer(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& inputs);

}  // namespace rf
