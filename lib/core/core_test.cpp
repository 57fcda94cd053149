#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "core/testing.hpp"
#include "core/threads.hpp"

namespace rf {
namespace {

using testing::entries;
using testing::tmpdir;

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  const std::string dir = tmpdir(), p = dir + "/out.json";
  write_text(p, "old\n");
  EXPECT_THROW(write_atomic(p,
                            [](const std::string& tmp) {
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
  json doc = {{"schema", "rf/set/1"},
              {"convention", "rf-zup"},
              {"iteration", 0},
              {"directions",
               {{{"id", 0}, {"theta_rad", 0.1}, {"phi_rad", 0.2}}, {{"id", 1}, {"theta_rad", "x"}, {"phi_rad", 0}}}}};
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

// A number JSON cannot hold is refused before anything is written, by its JSON pointer: nested, at the top level of
// an object, and the document itself; finite documents pass.
TEST(Manifest, NonFiniteNumbersAreNamedByTheirPointer) {
  setenv("RF_SCHEMA_DIR", RF_SOURCE_DIR "/schemas", 1);
  const double nan = std::nan(""), inf = HUGE_VAL;
  auto field_of = [](const json& doc) {
    try {
      manifest_text("x.json", doc, "set");
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("(none)");
  };
  json doc = {{"schema", "rf/set/1"},
              {"convention", "rf-zup"},
              {"iteration", 0},
              {"directions",
               {{{"id", 0}, {"theta_rad", 0.1}, {"phi_rad", 0.2}}, {{"id", 1}, {"theta_rad", 0.3}, {"phi_rad", 0}}}}};
  EXPECT_EQ(field_of(doc), "(none)");
  doc["directions"][1]["phi_rad"] = nan;
  EXPECT_EQ(field_of(doc), "/directions/1/phi_rad");
  doc["directions"][1]["phi_rad"] = 0.4;
  doc["a"] = -inf;
  EXPECT_EQ(field_of(doc), "/a");
  EXPECT_EQ(field_of(json(inf)), "/");
}

TEST(Progress, TimeLeftIsTheMeanTimePerItemTimesWhatRemains) {
  EXPECT_EQ(Progress::time_left(10, 0, 100), "");                  // nothing done yet: no estimate
  EXPECT_EQ(Progress::time_left(10, 25, 100), "about 30 s left");  // 0.4 s each, 75 to go
  EXPECT_EQ(Progress::time_left(100, 10, 100), "about 15 min 00 s left");
  EXPECT_EQ(Progress::time_left(3600, 1, 3), "about 2 h 00 min left");
}

// Every index once, batches in order and finished before after_batch; the first error by index, after its batch.
TEST(Threads, InBatchesRunsEveryIndexOnceInOrderedBatches) {
  std::vector<int> seen(10, 0);
  std::vector<std::pair<size_t, size_t>> batches;
  in_batches(
      10, 4, [&](size_t i) { ++seen[i]; },
      [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) EXPECT_EQ(seen[i], 1);
        batches.push_back({b, e});
      });
  EXPECT_EQ(seen, std::vector<int>(10, 1));
  EXPECT_EQ(batches, (std::vector<std::pair<size_t, size_t>>{{0, 4}, {4, 8}, {8, 10}}));
  std::vector<int> done(10, 0);
  try {
    in_batches(10, 4, [&](size_t i) {
      done[i] = 1;
      if (i == 6 || i == 5) throw Error("f" + std::to_string(i), "", "bad");
    });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "f5");
  }
  EXPECT_EQ(done, (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 1, 0, 0}));  // its batch finished, no later one began
  in_batches(0, 4, [&](size_t) { FAIL(); });
}

}  // namespace
}  // namespace rf
