// A cache of the images as the analysis sees them (cropped and box-filtered, raw floats), so that an adaptive
// iteration reads a neighbour's image without decoding its EXR again. Each entry records the identity of the image
// file it came from (device, inode, size, modification time) and the region and box; an entry is used only while all
// of these still match, and is written atomically, so it never disagrees with the images and a killed run leaves
// either the old entry or the new one. Deleting the cache folder costs only time.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "field/field.hpp"
#include "image/exr.hpp"

namespace rf {

// An image as the analysis sees it. A cache hit maps the entry read-only: no copy, no zeroed buffer (an adaptive
// iteration reads a hundred neighbours; copying them cost more than the inner products).
struct AnalysisImage {
  int width = 0, height = 0;
  std::string kernel;                   // the image's "kernel" attribute, "" if none
  std::shared_ptr<const float> pixels;  // width*height*3, as Image::rgb (owned, or the mapping)
  size_t size() const { return static_cast<size_t>(width) * height * 3; }
};

// <a, b> over the floats (same size), summed in double: eight partial sums over interleaved lanes, added pairwise
// at the end. The order is fixed, so a product is the same number on every run and with any threads; the eight
// independent sums let the additions overlap (one running sum is a chain of dependent additions) and each carries an
// eighth of the terms' rounding.
double inner_product(const AnalysisImage& a, const AnalysisImage& b);
// out[k] = inner_product(a, *b[k]) for every k, each the same number to the bit, in one pass over `a`: the floats are
// taken a block at a time, and a's block is multiplied with each b's while it is in the processor's cache, so `a` is
// read from memory once for all its partners instead of once per pair.
void inner_products(const AnalysisImage& a, const std::vector<const AnalysisImage*>& b, double* out);

// inner_products(a, b, out) (and *self = inner_product(a, a), if self is given) where `a` is the image of `path`, read
// from its cache entry a block at a time into one small buffer instead of mapped: on this project's virtual machines
// a page first touched costs about 1.4 us, and reading it into a buffer already touched about a third of that. Each
// number is the same to the bit. False, with nothing computed, when there is no cache or the entry is missing, stale,
// cut short or not one for `like`: then read_analysis_image (which decodes the EXR, or names what is wrong).
bool stream_inner_products(const std::string& path, const Image* like, const Roi& roi, int box,
                           const std::string& cache_dir, const std::vector<const AnalysisImage*>& b, double* out,
                           double* self = nullptr);

// crop_and_box(read_field_image(path, like), roi, box): from `cache_dir`/<file name>.f32 when that entry matches
// `path`, else from the EXR (and the entry is written). `cache_dir` empty: no cache. *hit (if given): from the cache.
AnalysisImage read_analysis_image(const std::string& path, const Image* like, const Roi& roi, int box,
                                  const std::string& cache_dir, bool* hit = nullptr);

// The entry read_analysis_image would write for `path` after decoding it, byte for byte, from the image `written` that
// was just written there in `format`: a capture step that has the pixels in memory stores it, so that the analysis
// never decodes a new image (at 453x224 a decode costs about as much as the rest of the analysis of that image).
// Nothing is stored when `cache_dir` is empty or a pixel is not finite (the analysis then reads the EXR and names it).
void store_analysis_image(const std::string& path, const Image& written, PixelFormat format, const Roi& roi, int box,
                          const std::string& cache_dir);

// Where a capture step stores its new images for the analysis: refine-next's --analysis-cache, --roi and --box.
struct AnalysisEntries {
  std::string dir;  // "": store nothing
  Roi roi;          // w = 0: the whole image
  int box = 1;
  void store(const std::string& path, const Image& written, PixelFormat format) const {
    store_analysis_image(path, written, format, roi, box, dir);
  }
};

}  // namespace rf
