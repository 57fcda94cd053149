#include "core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rf {

namespace {
std::string seconds(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%.0f min %02.0f s", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(b, sizeof b, "%.0f h %02.0f min", std::floor(s / 3600), std::fmod(s / 60, 60));
  return b;
}
}  // namespace

Progress::Progress(std::string tool, std::string unit, size_t total, bool quiet)
    : tool_(std::move(tool)),
      unit_(std::move(unit)),
      total_(total),
      on_(!quiet && isatty(2)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (printed_) std::fprintf(stderr, "\n");
}

std::string Progress::time_left(double elapsed_s, size_t done, size_t total) {
  if (done == 0 || done > total) return "";
  return "about " + seconds(elapsed_s / done * (total - done)) + " left";
}

void Progress::update(size_t done) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double el = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s: %zu / %zu %s, %s, %s\033[K", tool_.c_str(), done, total_, unit_.c_str(),
               seconds(el).c_str(), done < total_ ? time_left(el, done, total_).c_str() : "done");
  printed_ = true;
}

}  // namespace rf
