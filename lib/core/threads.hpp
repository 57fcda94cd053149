// How many worker threads the tools use.
#pragma once

namespace rf {

// $RF_THREADS if set (a positive number), else the hardware's.
int thread_count();

}  // namespace rf
