// Tool::run as every tool runs it: a signal mid-write leaves no temporary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "cli/tool.hpp"
#include "core/files.hpp"
#include "core/testing.hpp"

namespace rf {
namespace {

using testing::entries;
using testing::tmpdir;

void killed_mid_write(int sig, const std::string& p) {
  Tool tool("cli-test", "");
  char name[] = "cli-test", arg[] = "x";
  char* argv[] = {name, arg, nullptr};
  tool.app.allow_extras();
  std::exit(tool.run(2, argv, [&] {
    write_atomic(p, [&](const std::string& tmp) {
      write_text(tmp, "half");
      std::raise(sig);
    });
  }));
}

// A tool stopped by SIGTERM, SIGINT or SIGHUP while an output is half-written removes its temporary before it dies
// (Tool::run's handler): the old file stays and nothing else is left. The child dies by the signal itself.
TEST(AtomicWrite, ASignalMidWriteLeavesTheOldFileAndNoTemporary) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const std::string dir = tmpdir(), p = dir + "/out.json";
    write_text(p, "old\n");
    EXPECT_EXIT(killed_mid_write(sig, p), ::testing::KilledBySignal(sig), "");
    EXPECT_EQ(read_text(p), "old\n");
    EXPECT_EQ(entries(dir), 1) << "signal " << sig;
  }
}

}  // namespace
}  // namespace rf
