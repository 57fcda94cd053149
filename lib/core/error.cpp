#include "core/error.hpp"

namespace rf {
namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& reason) {
  std::string s;
  if (!file.empty()) s += file + ": ";
  if (!field.empty()) s += field + ": ";
  return s + reason;
}
}  // namespace

Error::Error(std::string file, std::string field, std::string reason)
    : std::runtime_error(compose(file, field, reason)),
      file_(std::move(file)),
      field_(std::move(field)),
      reason_(std::move(reason)) {}

Error Error::in_file(const std::string& file) const { return Error(file, field_, reason_); }

}  // namespace rf
