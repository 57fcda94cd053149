// rf::Error: every failure the tools report carries the file, the field and the reason.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace rf {

class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string field, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }
  // The same error with the file filled in when the library did not know it.
  Error in_file(const std::string& file) const;

 private:
  std::string file_, field_, reason_;
};

// A wrong combination or value of options: the tool exits 2 and points to --help.
class UsageError : public Error {
 public:
  UsageError(std::string field, std::string reason) : Error("", std::move(field), std::move(reason)) {}
};

// Runs fn; an rf::Error without a file gets `file`; another std::exception becomes an rf::Error in `file`.
template <class F>
auto with_file(const std::string& file, F&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw e.in_file(file);
  } catch (const std::exception& e) {
    throw Error(file, "", e.what());
  }
}

}  // namespace rf
