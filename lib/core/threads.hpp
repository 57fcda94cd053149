// How many worker threads the tools use, and the one way the library runs work on them in order.
#pragma once
#include <cstddef>
#include <functional>

namespace rf {

// $RF_THREADS if set (a positive number), else the hardware's.
int thread_count();

// job(i) for every i in [0, n), in batches of `threads` consecutive indices, one thread per index (plain threads,
// not OpenMP: an OpenMP team spinning between short regions starves readers of files). Each batch finishes before
// the next starts and before after_batch(begin, end) is called, so work that must see results in order (a sum, a
// progress line) goes there. An exception from a job is rethrown, for the lowest index that threw in its batch,
// once the batch's other jobs are done; no later batch starts.
void in_batches(size_t n, int threads, const std::function<void(size_t i)>& job,
                const std::function<void(size_t begin, size_t end)>& after_batch = nullptr);

}  // namespace rf
