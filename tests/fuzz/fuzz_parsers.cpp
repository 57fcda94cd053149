// libFuzzer harness (make fuzz) for the parsers that read what users and cameras hand the tools: manifests of every
// kind a tool reads (set, triangulation, weights, bracket, response), RTI .lp files, OpenEXR images, 8-bit frames
// (PNG, JPEG). The input's first byte chooses the parser, the rest is the file. A parser may refuse its input with
// an exception (the tools turn it into one line and exit 1); a crash, a sanitizer report, a leak or a hang is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "capture/replay.hpp"
#include "core/manifest.hpp"
#include "hdr/bracket.hpp"
#include "image/exr.hpp"
#include "mesh/triangulation_io.hpp"
#include "sphere/direction_set.hpp"

namespace {
const char* const kExt[] = {".json", ".json", ".json", ".json", ".json", ".lp", ".exr", ".png", ".jpg"};
constexpr int kParsers = sizeof kExt / sizeof kExt[0];

const std::string& folder() {
  static const std::string dir = [] {
    char t[] = "/tmp/rf-fuzz-XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const int which = data[0] % kParsers;
  const std::string path = folder() + "/input" + kExt[which];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    switch (which) {
      case 0: rf::read_set(path); break;
      case 1: rf::read_tri(path); break;
      case 2: rf::read_manifest(path, "weights"); break;
      case 3: rf::read_bracket(path); break;
      case 4: rf::read_response(path); break;
      case 5: rf::read_lp(path); break;
      case 6: rf::read_exr(path); break;
      case 7:
      case 8: rf::read_frame(path); break;
    }
  } catch (const std::exception&) {
  }
  return 0;
}
