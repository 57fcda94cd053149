// Progress on stderr for long steps: "tool: 120 / 400 images, 14 s, about 33 s left", rewritten in place at most
// every 0.2 s, only when stderr is a terminal (so logs and pipes get none) and not silenced with -q.
#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace rf {

class Progress {
 public:
  Progress(std::string tool, std::string unit, size_t total, bool quiet);
  ~Progress();  // ends the line
  void update(size_t done);
  // "about 33 s left" from the mean time per item so far; empty before the first item.
  static std::string time_left(double elapsed_s, size_t done, size_t total);

 private:
  std::string tool_, unit_;
  size_t total_;
  bool on_, printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace rf
