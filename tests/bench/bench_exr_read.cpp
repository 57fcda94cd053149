// Anchor for the relight benchmark: read the same EXRs with OpenEXR alone, `threads` files at a time, the way
// relight reads them, and touch every pixel (sum) so nothing is optimised away.
//   bench-exr-read DIR FIRST_ID COUNT THREADS
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfThreading.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <vector>

static double read_sum(const std::string& path) {
  Imf::InputFile f(path.c_str());
  const Imath::Box2i dw = f.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> px(static_cast<size_t>(w) * h * 3);
  Imf::FrameBuffer fb;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c)
    fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, px.data() + c, dw, 3 * sizeof(float), 3 * sizeof(float) * w));
  f.setFrameBuffer(fb);
  f.readPixels(dw.min.y, dw.max.y);
  double s = 0;
  for (float v : px) s += v;
  return s;
}

int main(int argc, char** argv) {
  if (argc != 5) return 2;
  const std::string dir = argv[1];
  const int first = std::atoi(argv[2]), count = std::atoi(argv[3]), threads = std::atoi(argv[4]);
  Imf::setGlobalThreadCount(0);
  const auto t0 = std::chrono::steady_clock::now();
  double total = 0;
  for (int start = 0; start < count; start += threads) {
    std::vector<std::future<double>> jobs;
    for (int j = start; j < std::min(count, start + threads); ++j)
      jobs.push_back(std::async(std::launch::async, read_sum, dir + "/" + std::to_string(first + j) + ".exr"));
    for (auto& j : jobs) total += j.get();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.6f %g\n", s, total);
  return 0;
}
