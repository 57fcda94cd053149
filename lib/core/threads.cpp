#include "core/threads.hpp"

#include <cstdlib>
#include <thread>

namespace rf {

int thread_count() {
  if (const char* env = std::getenv("RF_THREADS"); env && *env) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

}  // namespace rf
