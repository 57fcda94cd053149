#include "field/analysis_cache.hpp"

#include <fcntl.h>
#include <half.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"

namespace rf {

namespace {

constexpr char kMagic[8] = {'r', 'f', 'c', 'a', 'c', 'h', 'e', '2'};

// Fixed-size header in host byte order (a cache is local to the machine that wrote it), then the kernel's name
// padded to 4 bytes (so that the floats after it are aligned where the entry is mapped), then the floats.
struct Header {
  char magic[8];
  uint64_t dev, ino, size;
  int64_t mtime_ns;
  int32_t roi[4], box, source_w, source_h, width, height, kernel_len;
};

static_assert(sizeof(Header) % 4 == 0, "the floats after the header must be aligned");

bool identity(const std::string& path, Header& h) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return false;
  h.dev = st.st_dev, h.ino = st.st_ino, h.size = static_cast<uint64_t>(st.st_size);
  h.mtime_ns = static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  return true;
}

// The header an entry for `path` (as it is now), `roi` and `box` must have; false if the file is not there.
bool wanted(const std::string& path, const Roi& roi, int box, Header& h) {
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  if (!identity(path, h)) return false;
  h.roi[0] = roi.x, h.roi[1] = roi.y, h.roi[2] = roi.w, h.roi[3] = roi.h, h.box = box;
  return true;
}

size_t padded(int32_t kernel_len) { return (static_cast<size_t>(kernel_len) + 3) / 4 * 4; }

AnalysisImage owned(Image img, const std::string& kernel) {
  AnalysisImage a;
  a.width = img.width, a.height = img.height, a.kernel = kernel;
  auto held = std::make_shared<std::vector<float>>(std::move(img.rgb));
  a.pixels = std::shared_ptr<const float>(held, held->data());
  return a;
}

std::string kernel_of(const Image& img) {
  const auto k = img.attrs.find("kernel");
  return k == img.attrs.end() ? "" : k->second;
}

AnalysisImage uncached(const std::string& path, const Image* like, const Roi& roi, int box) {
  const Image source = read_field_image(path, like);
  return owned(crop_and_box(source, roi, box, path), kernel_of(source));
}

// Whether the header `g` of an entry of `len` bytes is one for `want` and the entry is whole.
bool entry_ok(const Header& g, const Header& want, size_t len) {
  if (std::memcmp(g.magic, kMagic, sizeof kMagic) != 0 || g.dev != want.dev || g.ino != want.ino ||
      g.size != want.size || g.mtime_ns != want.mtime_ns || std::memcmp(g.roi, want.roi, sizeof want.roi) != 0 ||
      g.box != want.box || g.width <= 0 || g.height <= 0 || g.kernel_len < 0 || g.kernel_len >= 4096)
    return false;
  const size_t floats = static_cast<size_t>(g.width) * g.height * 3;
  return len == sizeof(Header) + padded(g.kernel_len) + floats * sizeof(float);  // not cut short or padded
}

// The checks read_field_image makes against `like`, on an entry's recorded source size and kernel.
bool like_ok(const Header& g, const std::string& kernel, const Image* like) {
  if (!like) return true;
  const auto k = like->attrs.find("kernel");
  return g.source_w == like->width && g.source_h == like->height &&
         (kernel.empty() || k == like->attrs.end() || k->second == kernel);
}

// The entry mapped, if it is one for `want` and whole; else nothing.
bool map_entry(const std::string& entry, const Header& want, AnalysisImage* out, Header* got) {
  const int fd = ::open(entry.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st;
  void* base = MAP_FAILED;
  size_t len = 0;
  if (::fstat(fd, &st) == 0 && static_cast<size_t>(st.st_size) >= sizeof(Header)) {
    len = static_cast<size_t>(st.st_size);
    base = ::mmap(nullptr, len, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  }
  ::close(fd);
  if (base == MAP_FAILED) return false;
  std::shared_ptr<void> map(base, [len](void* p) { ::munmap(p, len); });
  std::memcpy(got, base, sizeof *got);
  const Header& g = *got;
  if (!entry_ok(g, want, len)) return false;
  const char* bytes = static_cast<const char*>(base);
  out->width = g.width, out->height = g.height;
  out->kernel.assign(bytes + sizeof(Header), static_cast<size_t>(g.kernel_len));
  // the entry's floats, as write_parts wrote them, at an offset of a multiple of 4 in a page-aligned mapping
  // cppcheck-suppress invalidPointerCast
  const float* pixels = reinterpret_cast<const float*>(bytes + sizeof(Header) + padded(g.kernel_len));
  out->pixels = std::shared_ptr<const float>(map, pixels);
  return true;
}

// `bytes` bytes at `offset` of `fd` into `to`; false if the file ends first or cannot be read.
bool read_at(int fd, void* to, size_t bytes, size_t offset) {
  char* p = static_cast<char*>(to);
  while (bytes > 0) {
    const ssize_t got = ::pread(fd, p, bytes, static_cast<off_t>(offset));
    if (got <= 0) return false;
    p += got, offset += static_cast<size_t>(got), bytes -= static_cast<size_t>(got);
  }
  return true;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The cache entry of the image at `path`: <cache_dir>/<its file name>.f32
std::string entry_path(const std::string& cache_dir, const std::string& path) {
  return cache_dir + "/" + base_name(path) + ".f32";
}

// The entry for `want` written (atomically) from the image as read from its file; the image as the analysis sees it.
// Only the attribute the checks need is kept.
AnalysisImage store(const std::string& path, const std::string& entry, const Header& want, Image source, const Roi& roi,
                    int box) {
  const std::string kernel = kernel_of(source);
  const int source_w = source.width, source_h = source.height;
  const bool whole = box == 1 && (roi.w == 0 || (roi.x == 0 && roi.y == 0 && roi.w == source_w && roi.h == source_h));
  Image cropped = whole ? std::move(source) : crop_and_box(source, roi, box, path);  // box 1 of the whole: itself
  Header h = want;
  h.source_w = source_w, h.source_h = source_h, h.width = cropped.width, h.height = cropped.height;
  h.kernel_len = static_cast<int32_t>(kernel.size());
  std::string head(reinterpret_cast<const char*>(&h), sizeof h);
  head += kernel;
  head.append(padded(h.kernel_len) - kernel.size(), '\0');
  write_parts(entry, {head, {reinterpret_cast<const char*>(cropped.rgb.data()), cropped.rgb.size() * sizeof(float)}});
  return owned(std::move(cropped), kernel);
}

}  // namespace

namespace {
// Four lanes of doubles (two SSE2 registers, or one AVX register where the processor has it): GCC's vector
// extensions, whose lanes are added and multiplied each on its own, in IEEE order, as a scalar loop would.
typedef double Lanes4 __attribute__((vector_size(32)));
typedef float Floats4 __attribute__((vector_size(16)));
struct Sums {
  double lane[8];  // plain doubles in memory (a vector type there would need 32-byte alignment)
};

// The eight lanes of every pair over `count` floats (a multiple of 8), added to s[k]: x[i] * y[k][offset + i] for i
// in [0, count), where x is the block of `a` that starts at float `offset` (a multiple of 8). The lane of float i is
// i % 8, and each lane's terms are added in the order of i, whatever the blocks.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void add_lanes(const float* x, const float* const* y, size_t offset, size_t pairs, size_t count, Sums* s) {
  for (size_t k = 0; k < pairs; ++k) {
    Lanes4 lo, hi;
    std::memcpy(&lo, s[k].lane, sizeof lo), std::memcpy(&hi, s[k].lane + 4, sizeof hi);
    const float* yk = y[k] + offset;
    for (size_t i = 0; i < count; i += 8) {
      Floats4 xa, xb, ya, yb;
      std::memcpy(&xa, x + i, sizeof xa), std::memcpy(&xb, x + i + 4, sizeof xb);
      std::memcpy(&ya, yk + i, sizeof ya), std::memcpy(&yb, yk + i + 4, sizeof yb);
      lo += __builtin_convertvector(xa, Lanes4) * __builtin_convertvector(ya, Lanes4);
      hi += __builtin_convertvector(xb, Lanes4) * __builtin_convertvector(yb, Lanes4);
    }
    std::memcpy(s[k].lane, &lo, sizeof lo), std::memcpy(s[k].lane + 4, &hi, sizeof hi);
  }
}

// Each pair's sum: the tail floats [whole, n) (fewer than 8, the last block's end) added to the lanes, then the
// lanes added pairwise.
double finish(Sums s, const float* x_tail, const float* y_tail, size_t tail) {
  double* l = s.lane;
  for (size_t i = 0; i < tail; ++i) l[i] += static_cast<double>(x_tail[i]) * y_tail[i];
  return ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]));
}

// a block of 2048 floats (8 KiB) of `a` stays in the first-level cache while each partner's block goes by
constexpr size_t kBlock = 2048;
// a streamed entry is read 32768 floats (128 KiB) at a time into one buffer: shorter reads cost more in calls
constexpr size_t kStreamBlock = 32768;
static_assert(kBlock % 8 == 0 && kStreamBlock % 8 == 0, "blocks keep every float in its lane");

std::vector<const float*> pixels_of(const std::vector<const AnalysisImage*>& b, size_t n) {
  std::vector<const float*> y(b.size());
  for (size_t k = 0; k < b.size(); ++k) {
    if (b[k]->size() != n) throw Error("", "", "inner product of images of different sizes");
    y[k] = b[k]->pixels.get();
  }
  return y;
}
}  // namespace

void inner_products(const AnalysisImage& a, const std::vector<const AnalysisImage*>& b, double* out) {
  const size_t n = a.size(), whole = n - n % 8, pairs = b.size();
  std::vector<Sums> s(pairs, Sums{});
  const std::vector<const float*> y = pixels_of(b, n);
  const float* x = a.pixels.get();
  for (size_t begin = 0; begin < whole; begin += kBlock)
    add_lanes(x + begin, y.data(), begin, pairs, std::min(whole - begin, kBlock), s.data());
  for (size_t k = 0; k < pairs; ++k) out[k] = finish(s[k], x + whole, y[k] + whole, n - whole);
}

bool stream_inner_products(const std::string& path, const Image* like, const Roi& roi, int box,
                           const std::string& cache_dir, const std::vector<const AnalysisImage*>& b, double* out,
                           double* self) {
  Header want{}, g{};
  if (cache_dir.empty() || !wanted(path, roi, box, want)) return false;
  const std::string entry = entry_path(cache_dir, path);
  const int fd = ::open(entry.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const std::shared_ptr<void> closer(nullptr, [fd](void*) { ::close(fd); });
  struct stat st;
  if (::fstat(fd, &st) != 0 || !read_at(fd, &g, sizeof g, 0) || !entry_ok(g, want, static_cast<size_t>(st.st_size)))
    return false;
  std::string kernel(static_cast<size_t>(g.kernel_len), '\0');
  if (!read_at(fd, kernel.data(), kernel.size(), sizeof g) || !like_ok(g, kernel, like)) return false;
  const size_t n = static_cast<size_t>(g.width) * g.height * 3, whole = n - n % 8, pairs = b.size();
  const size_t offset = sizeof g + padded(g.kernel_len);
  const std::vector<const float*> y = pixels_of(b, n);
  std::vector<Sums> s(pairs, Sums{});
  Sums own{};
  std::vector<float> block(std::min(n, kStreamBlock));
  const float* x = block.data();
  for (size_t begin = 0; begin < n; begin += kStreamBlock) {
    const size_t count = std::min(n - begin, kStreamBlock), lanes = begin < whole ? std::min(count, whole - begin) : 0;
    if (!read_at(fd, block.data(), count * sizeof(float), offset + begin * sizeof(float))) return false;
    add_lanes(x, y.data(), begin, pairs, lanes, s.data());
    if (self) add_lanes(x, &x, 0, 1, lanes, &own);
  }
  // the tail is the last block's end
  const float* x_tail = x + (whole - (n - 1) / kStreamBlock * kStreamBlock);
  for (size_t k = 0; k < pairs; ++k) out[k] = finish(s[k], x_tail, y[k] + whole, n - whole);
  if (self) *self = finish(own, x_tail, x_tail, n - whole);
  return true;
}

double inner_product(const AnalysisImage& a, const AnalysisImage& b) {
  double out = 0;
  inner_products(a, {&b}, &out);
  return out;
}

AnalysisImage read_analysis_image(const std::string& path, const Image* like, const Roi& roi, int box,
                                  const std::string& cache_dir, bool* hit) {
  if (hit) *hit = false;
  if (cache_dir.empty()) return uncached(path, like, roi, box);
  Header want{};
  if (!wanted(path, roi, box, want)) return uncached(path, like, roi, box);  // names the error
  const std::string entry = entry_path(cache_dir, path);

  AnalysisImage img;
  Header got{};
  if (map_entry(entry, want, &img, &got)) {
    if (!like_ok(got, img.kernel, like)) return uncached(path, like, roi, box);  // throws the size or kernel message
    if (hit) *hit = true;
    return img;
  }
  // Missing, stale or cut short: from the EXR, and the entry (re)written
  return store(path, entry, want, read_field_image(path, like), roi, box);
}

void store_analysis_image(const std::string& path, const Image& written, PixelFormat format, const Roi& roi, int box,
                          const std::string& cache_dir) {
  if (cache_dir.empty()) return;
  Header want{};
  if (!wanted(path, roi, box, want)) throw Error(path, "", "is not there: store its analysis entry after writing it");
  // the pixels as reading the file gives them back: a half image is each float rounded to half
  Image as_read = written;
  if (format == PixelFormat::half)
    for (float& v : as_read.rgb) v = static_cast<float>(half(v));
  for (const float v : as_read.rgb)
    if (!std::isfinite(v)) return;  // the analysis reads the EXR and names the pixel
  std::error_code ec;
  std::filesystem::create_directories(cache_dir, ec);
  if (ec) throw Error(cache_dir, "", "cannot create the analysis cache folder: " + ec.message());
  store(path, entry_path(cache_dir, path), want, std::move(as_read), roi, box);
}

}  // namespace rf
