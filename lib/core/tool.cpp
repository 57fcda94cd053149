#include "core/tool.hpp"

#include <omp.h>

#include <iostream>
#include <thread>

#include "core/error.hpp"

#ifndef RF_VERSION
#define RF_VERSION "0.0.0"
#endif

namespace rf {

Tool::Tool(std::string name, std::string description) : app(std::move(description), name), name_(std::move(name)) {
  app.set_version_flag("--version", name_ + " (rf toolkit) " RF_VERSION);
}

int Tool::run(int argc, char** argv, const std::function<void()>& body) {
  for (int i = 1; i < argc; ++i) args_.emplace_back(argv[i]);
  if (argc == 1) {
    std::cerr << app.help();
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << name_ << ": " << e.what() << " (see " << name_ << " --help)\n";
    return 2;
  }
  omp_set_num_threads(thread_count());
  try {
    body();
  } catch (const std::exception& e) {
    std::cerr << (name_ + ": " + e.what() + "\n") << std::flush;
    return 1;
  }
  return 0;
}

int thread_count() {
  if (const char* env = std::getenv("RF_THREADS"); env && *env) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

}  // namespace rf
