#include "cli/tool.hpp"

#include <omp.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/threads.hpp"

#ifndef RF_VERSION
#define RF_VERSION "0.0.0"
#endif

namespace rf {

Tool::Tool(std::string name, std::string description) : app(std::move(description), name), name_(std::move(name)) {
  app.set_version_flag("--version", name_ + " (rf toolkit) " RF_VERSION);
}

namespace {
// s as a whole number (strtod's syntax, so "nan" and "inf" are numbers too).
bool as_number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// A message is one line: line breaks that came with input text (a file name, a JSON string) are shown as \n.
std::string one_line(std::string s) {
  for (size_t p = 0; (p = s.find_first_of("\r\n", p)) != std::string::npos;)
    s.replace(p, 1, s[p] == '\n' ? "\\n" : "\\r");
  return s;
}
}  // namespace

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
  // No option takes NaN or an infinity (CLI11's ranges let NaN through): every value that reads as a number is finite.
  std::function<std::string(const CLI::App&)> non_finite = [&](const CLI::App& a) -> std::string {
    for (const CLI::Option* o : a.get_options())
      for (const std::string& r : o->results()) {
        std::stringstream parts(r);
        std::string t;
        while (std::getline(parts, t, ',')) {
          double v;
          if (as_number(t, v) && !std::isfinite(v)) return o->get_name() + ": " + t + " is not a finite number";
        }
      }
    for (const CLI::App* sub : a.get_subcommands({})) {
      const std::string m = non_finite(*sub);
      if (!m.empty()) return m;
    }
    return "";
  };
  if (const std::string m = non_finite(app); !m.empty()) {
    std::cerr << name_ << ": " << m << " (see " << name_ << " --help)\n";
    return 2;
  }
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    struct sigaction sa {};
    sa.sa_handler = [](int s) {
      remove_temps_now();
      ::signal(s, SIG_DFL);
      ::raise(s);
    };
    ::sigaction(sig, &sa, nullptr);
  }
  omp_set_num_threads(thread_count());
  try {
    body();
  } catch (const UsageError& e) {
    std::cerr << (name_ + ": " + one_line(e.what()) + " (see " + name_ + " --help)\n") << std::flush;
    return 2;
  } catch (const CLI::ParseError& e) {  // an option that only the body can know is required (a mode's own)
    std::cerr << (name_ + ": " + one_line(e.what()) + " (see " + name_ + " --help)\n") << std::flush;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << (name_ + ": " + one_line(e.what()) + "\n") << std::flush;
    return 1;
  }
  return 0;
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v;
        return as_number(s, v) && v > 0 ? "" : "Value " + s + " is not a number above 0";
      },
      "POSITIVE");
}

CLI::Validator non_negative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v;
        return as_number(s, v) && v >= 0 ? "" : "Value " + s + " is not a number of 0 or more";
      },
      "NON-NEGATIVE");
}

CLI::Validator count_or_auto(int max) {
  return CLI::Validator(
      [max](std::string& v) {
        const bool count = !v.empty() && v.size() <= 9 && v.find_first_not_of("0123456789") == std::string::npos &&
                           std::stoi(v) <= max;
        return v == "auto" || count
                   ? std::string()
                   : "is \"" + v + "\"; expected a count from 0 to " + std::to_string(max) + ", or auto";
      },
      "COUNT|auto");
}

}  // namespace rf
