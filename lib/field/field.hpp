// The captured reflectance field: images/<id>.exr by direction id, summed with weights (relighting, Eq. 4) and
// compared against references (the error of section 8.3.1).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "light/interpolation.hpp"

namespace rf {

// <dir>/<id>.exr
std::string image_path(const std::string& dir, int id);

// Reads an image of the field and checks it: finite pixels, and (when `like` is given) the same size and kernel.
Image read_field_image(const std::string& path, const Image* like = nullptr);

struct WeightedImage {
  std::string path;
  std::array<double, 3> k;
};

// I = sum_i k_i I_i per channel, accumulated in double in list order (so the result does not depend on the number
// of threads). Images are read `threads` at a time in parallel and dropped once added: peak memory is the
// accumulator plus `threads` images. Terms with k = 0 are not read. (The caller chooses OpenEXR's own pool: with
// files read in parallel, set_exr_threads(0) keeps each read on its thread.)
Image weighted_sum(const std::vector<WeightedImage>& terms, int threads,
                   const std::function<void(size_t done, size_t total)>& progress = {});

struct Roi {
  int x = 0, y = 0, w = 0, h = 0;  // w = 0: the whole image
};
// Crop to roi, then average k x k boxes (a partial box at the edge is dropped), as the paper did before comparing.
Image crop_and_box(const Image& img, const Roi& roi, int box, const std::string& path);

// The field's image at a direction: its (at most three) images weighted by lambda (Eq. 9), indexed by vertex;
// the size and attributes of field[0].
Image predict(const Lambda& l, const std::vector<Image>& field);
// The same with a weight per image of the field (an RBF's dense weights, light/rbf.hpp).
Image predict(const std::vector<double>& w, const std::vector<Image>& field);

// Sum of squared differences over pixels and channels.
double sse(const Image& a, const Image& b);
double sum_squares(const Image& a);

}  // namespace rf
