#include "field/analysis_cache.hpp"

#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

namespace {

constexpr char kMagic[8] = {'r', 'f', 'c', 'a', 'c', 'h', 'e', '1'};

// Fixed-size header in host byte order (a cache is local to the machine that wrote it).
struct Header {
  char magic[8];
  uint64_t dev, ino, size;
  int64_t mtime_ns;
  int32_t roi[4], box, source_w, source_h, width, height, kernel_len;
};

bool identity(const std::string& path, Header& h) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return false;
  h.dev = st.st_dev, h.ino = st.st_ino, h.size = static_cast<uint64_t>(st.st_size);
  h.mtime_ns = static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  return true;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

Image read_analysis_image(const std::string& path, const Image* like, const Roi& roi, int box,
                          const std::string& cache_dir, bool* hit) {
  if (hit) *hit = false;
  if (cache_dir.empty()) return crop_and_box(read_field_image(path, like), roi, box, path);
  Header want{};
  std::memcpy(want.magic, kMagic, sizeof kMagic);
  if (!identity(path, want)) return crop_and_box(read_field_image(path, like), roi, box, path);  // names the error
  want.roi[0] = roi.x, want.roi[1] = roi.y, want.roi[2] = roi.w, want.roi[3] = roi.h, want.box = box;
  const std::string entry = cache_dir + "/" + base_name(path) + ".f32";

  std::ifstream in(entry, std::ios::binary);
  Header got{};
  if (in && in.read(reinterpret_cast<char*>(&got), sizeof got) && std::memcmp(got.magic, kMagic, sizeof kMagic) == 0 &&
      got.dev == want.dev && got.ino == want.ino && got.size == want.size && got.mtime_ns == want.mtime_ns &&
      std::memcmp(got.roi, want.roi, sizeof want.roi) == 0 && got.box == want.box && got.width > 0 && got.height > 0 &&
      got.kernel_len >= 0 && got.kernel_len < 4096) {
    std::string kernel(static_cast<size_t>(got.kernel_len), '\0');
    Image img;
    img.width = got.width, img.height = got.height;
    img.rgb.resize(static_cast<size_t>(got.width) * got.height * 3);
    const std::streamsize bytes = static_cast<std::streamsize>(img.rgb.size() * sizeof(float));
    if (in.read(kernel.data(), got.kernel_len) && in.read(reinterpret_cast<char*>(img.rgb.data()), bytes) &&
        in.peek() == std::char_traits<char>::eof()) {
      if (!kernel.empty()) img.attrs["kernel"] = kernel;
      if (like) {  // the checks read_field_image makes, on the recorded source size and kernel
        if (got.source_w != like->width || got.source_h != like->height)
          return crop_and_box(read_field_image(path, like), roi, box, path);  // throws the size message
        const auto k = like->attrs.find("kernel");
        if (!kernel.empty() && k != like->attrs.end() && k->second != kernel)
          return crop_and_box(read_field_image(path, like), roi, box, path);  // throws the kernel message
      }
      if (hit) *hit = true;
      return img;
    }
  }
  // Missing, stale or cut short: from the EXR, and the entry (re)written. Only the attribute the checks need is kept.
  const Image source = read_field_image(path, like);
  Image img = crop_and_box(source, roi, box, path);
  const auto k = source.attrs.find("kernel");
  const std::string kernel = k == source.attrs.end() ? "" : k->second;
  Header h = want;
  h.source_w = source.width, h.source_h = source.height, h.width = img.width, h.height = img.height;
  h.kernel_len = static_cast<int32_t>(kernel.size());
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  bytes += kernel;
  bytes.append(reinterpret_cast<const char*>(img.rgb.data()), img.rgb.size() * sizeof(float));
  write_bytes(entry, bytes);
  img.attrs.clear();
  if (!kernel.empty()) img.attrs["kernel"] = kernel;
  return img;
}

}  // namespace rf
