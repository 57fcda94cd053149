#include "core/manifest.hpp"

#include <unistd.h>

#include <cmath>
#include <map>
#include <mutex>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "core/error.hpp"
#include "core/files.hpp"

#ifndef RF_VERSION
#define RF_VERSION "0.0.0"
#endif

namespace rf {

std::string exe_dir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<size_t>(n));
  return p.substr(0, p.find_last_of('/'));
}

namespace {

// JSON path of a valijson context, e.g. ["<root>", "[directions]", "[3]", "[theta_rad]"] -> directions[3].theta_rad
std::string json_path(const std::vector<std::string>& context) {
  std::string out;
  for (const auto& c : context) {
    if (c == "<root>") continue;
    std::string key = c;
    if (key.size() >= 2 && key.front() == '[' && key.back() == ']') key = key.substr(1, key.size() - 2);
    bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
    if (index)
      out += "[" + key + "]";
    else
      out += (out.empty() ? "" : ".") + key;
  }
  return out.empty() ? "(document)" : out;
}

const valijson::Schema& schema_for(const std::string& kind) {
  static std::mutex mu;
  static std::map<std::string, std::unique_ptr<valijson::Schema>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(kind);
  if (it != cache.end()) return *it->second;
  const std::string path = schema_dir() + "/" + kind + ".schema.json";
  if (!file_exists(path)) throw Error(path, "", "schema not found (install schemas/ beside bin/ or set RF_SCHEMA_DIR)");
  json doc = with_file(path, [&] { return json::parse(read_text(path)); });
  auto schema = std::make_unique<valijson::Schema>();
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter adapter(doc);
  with_file(path, [&] { parser.populateSchema(adapter, *schema); });
  return *cache.emplace(kind, std::move(schema)).first->second;
}

}  // namespace

std::string schema_dir() {
  if (const char* env = std::getenv("RF_SCHEMA_DIR"); env && *env) return env;
  const std::string dir = exe_dir();
  for (const std::string& cand : {dir + "/../schemas", dir + "/../share/rf/schemas"})
    if (file_exists(cand)) return cand;
  return dir + "/../schemas";
}

std::string schema_id(const std::string& kind) { return "rf/" + kind + "/1"; }

void validate(const json& doc, const std::string& kind) {
  const valijson::Schema& schema = schema_for(kind);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(doc);
  if (validator.validate(schema, target, &results)) return;
  // valijson reports the enclosing failures last; the first error is the most specific one.
  valijson::ValidationResults::Error err;
  results.popError(err);
  throw Error("", json_path(err.context), err.description);
}

json read_manifest(const std::string& path, const std::vector<std::string>& kinds, std::string* kind_out) {
  const std::string text = read_text(path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();  // drop nlohmann's "[json.exception.parse_error.101] " prefix
    if (auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != std::string::npos)
      what = what.substr(p + 2);
    throw Error(path, "", "malformed JSON: " + what);
  }
  std::string accepted;
  for (const auto& k : kinds) accepted += (accepted.empty() ? "" : " or ") + schema_id(k);
  if (!doc.is_object() || !doc.contains("schema") || !doc["schema"].is_string())
    throw Error(path, "schema", "missing; expected \"" + accepted + "\"");
  const std::string id = doc["schema"].get<std::string>();
  for (const auto& k : kinds) {
    if (id != schema_id(k)) continue;
    with_file(path, [&] { validate(doc, k); });
    if (kind_out) *kind_out = k;
    return doc;
  }
  throw Error(path, "schema", "is \"" + id + "\"; expected " + accepted);
}

namespace {
// Whether doc holds a number that is NaN or infinite (JSON has none: it would be written as null); *at receives the
// first one's JSON pointer below doc, built only on the way back from it, so that a document without one costs no
// strings.
bool non_finite_at(const json& doc, std::string* at) {
  if (doc.is_number_float()) {
    if (std::isfinite(doc.get<double>())) return false;
    at->clear();
    return true;
  }
  if (doc.is_object()) {
    for (auto it = doc.begin(); it != doc.end(); ++it)
      if (non_finite_at(it.value(), at)) {
        *at = "/" + it.key() + *at;
        return true;
      }
  } else if (doc.is_array()) {
    for (size_t i = 0; i < doc.size(); ++i)
      if (non_finite_at(doc[i], at)) {
        *at = "/" + std::to_string(i) + *at;
        return true;
      }
  }
  return false;
}
}  // namespace

std::string manifest_text(const std::string& path, const json& doc, const std::string& kind) {
  if (std::string at; non_finite_at(doc, &at))
    throw Error(path, at.empty() ? "/" : at,
                "is not a finite number (an input or option out of range?); nothing written");
  with_file(path, [&] { validate(doc, kind); });
  return doc.dump(1) + "\n";
}

void write_manifest(const std::string& path, const json& doc, const std::string& kind) {
  write_text(path, manifest_text(path, doc, kind));
}

json producer(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& inputs) {
  return json{{"tool", tool}, {"version", RF_VERSION}, {"args", args}, {"inputs", inputs}};
}

}  // namespace rf
