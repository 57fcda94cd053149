#include "core/threads.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <future>
#include <thread>
#include <vector>

namespace rf {

int thread_count() {
  if (const char* env = std::getenv("RF_THREADS"); env && *env) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

void in_batches(size_t n, int threads, const std::function<void(size_t)>& job,
                const std::function<void(size_t, size_t)>& after_batch) {
  const size_t step = static_cast<size_t>(std::max(1, threads));
  for (size_t begin = 0; begin < n; begin += step) {
    const size_t end = std::min(n, begin + step);
    std::vector<std::future<void>> jobs;
    for (size_t i = begin; i < end; ++i) jobs.push_back(std::async(std::launch::async, job, i));
    std::exception_ptr first;
    for (auto& j : jobs) {  // every job waited for, the first error (in index order) kept
      try {
        j.get();
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
    if (after_batch) after_batch(begin, end);
  }
}

}  // namespace rf
