// The frame every executable shares: CLI11 options, --help/--version, exit codes and one-line errors.
//   usage errors -> exit 2, data or I/O failures -> exit 1, "tool: file: what is wrong" on stderr.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/threads.hpp"

namespace rf {

class Tool {
 public:
  Tool(std::string name, std::string description);
  CLI::App app;
  const std::string& name() const { return name_; }
  // The arguments as given (for the producer record of outputs).
  const std::vector<std::string>& args() const { return args_; }
  // Parses argv, then calls body(); returns the process exit code.
  int run(int argc, char** argv, const std::function<void()>& body);

 private:
  std::string name_;
  std::vector<std::string> args_;
};

// An option check: a number above 0 (CLI11's PositiveNumber names the largest double in its message).
CLI::Validator positive();
CLI::Validator non_negative();          // a number of 0 or more
CLI::Validator count_or_auto(int max);  // a whole number from 0 to max, or "auto"

}  // namespace rf
