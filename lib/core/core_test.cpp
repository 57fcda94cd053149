#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <dirent.h>

#include <csignal>
#include <cstdlib>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "cli/tool.hpp"

namespace rf {
namespace {

std::string tmpdir() {
  char t[] = "/tmp/rf-core-XXXXXX";
  return std::string(mkdtemp(t));
}

int entries(const std::string& dir) {
  int n = 0;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    n += name != "." && name != "..";  // temporaries start with a dot: count them
  }
  closedir(d);
  return n;
}

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  const std::string dir = tmpdir(), p = dir + "/out.json";
  write_text(p, "old\n");
  EXPECT_THROW(write_atomic(p, [](const std::string& tmp) {
                 write_text(tmp, "half");
                 throw Error(tmp, "", "killed mid-write");
               }),
               Error);
  EXPECT_EQ(read_text(p), "old\n");
  EXPECT_EQ(entries(dir), 1);  // the temporary is gone
  write_text(p, "new\n");
  EXPECT_EQ(read_text(p), "new\n");
  EXPECT_EQ(entries(dir), 1);
}

void killed_mid_write(int sig, const std::string& p) {
  Tool tool("core-test", "");
  char name[] = "core-test", arg[] = "x";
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

TEST(AtomicWrite, MissingFolderIsAnErrorNamingTheTarget) {
  try {
    write_text("/nonexistent-folder/x.json", "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent-folder/x.json");
  }
}

TEST(Manifest, ValidationNamesTheFieldPath) {
  setenv("RF_SCHEMA_DIR", RF_SOURCE_DIR "/schemas", 1);
  json doc = {{"schema", "rf/set/1"}, {"convention", "rf-zup"}, {"iteration", 0},
              {"directions", {{{"id", 0}, {"theta_rad", 0.1}, {"phi_rad", 0.2}}, {{"id", 1}, {"theta_rad", "x"}, {"phi_rad", 0}}}}};
  try {
    validate(doc, "set");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "directions[1].theta_rad") << e.what();
  }
  doc["directions"][1]["theta_rad"] = 0.5;
  EXPECT_NO_THROW(validate(doc, "set"));
  const std::string dir = tmpdir();
  write_manifest(dir + "/s.json", doc, "set");
  EXPECT_EQ(read_manifest(dir + "/s.json", "set"), doc);
  doc["schema"] = "rf/tri/1";
  write_text(dir + "/wrong.json", doc.dump());
  try {
    read_manifest(dir + "/wrong.json", "set");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/wrong.json: schema: is \"rf/tri/1\"; expected rf/set/1");
  }
}

TEST(Progress, TimeLeftIsTheMeanTimePerItemTimesWhatRemains) {
  EXPECT_EQ(Progress::time_left(10, 0, 100), "");                 // nothing done yet: no estimate
  EXPECT_EQ(Progress::time_left(10, 25, 100), "about 30 s left");  // 0.4 s each, 75 to go
  EXPECT_EQ(Progress::time_left(100, 10, 100), "about 15 min 00 s left");
  EXPECT_EQ(Progress::time_left(3600, 1, 3), "about 2 h 00 min left");
}

}  // namespace
}  // namespace rf
