#include "sim/camera.hpp"

#include <algorithm>
#include <cmath>

namespace rf {

namespace {
uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// A standard normal from a counter (Box-Muller on two hashed uniforms).
double gaussian(uint64_t key) {
  const uint64_t a = splitmix64(key), b = splitmix64(key ^ 0x5851f42d4c957f2dull);
  const double u1 = (static_cast<double>(a >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = static_cast<double>(b >> 11) / 9007199254740992.0;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}
}  // namespace

Image8 expose(const Image& radiance, double exposure_s, const CameraModel& m, uint64_t frame_seed) {
  Image8 out;
  out.width = radiance.width, out.height = radiance.height;
  out.rgb.resize(radiance.rgb.size());
  const uint64_t base = splitmix64(m.seed * 0x100000001b3ull ^ frame_seed);
  for (size_t i = 0; i < radiance.rgb.size(); ++i) {
    const double x = m.gain * std::max(0.0f, radiance.rgb[i]) * exposure_s;
    double noisy = x;
    if (m.full_well > 0) {
      const double electrons = x * m.full_well;
      const double sigma = std::sqrt(electrons + m.read_noise * m.read_noise);
      noisy = std::max(0.0, electrons + sigma * gaussian(base + i)) / m.full_well;
    }
    const double code = 255 * std::pow(std::min(1.0, noisy), 1 / m.gamma);
    out.rgb[i] = static_cast<uint8_t>(std::clamp<long>(std::lround(code), 0, 255));
  }
  return out;
}

}  // namespace rf
