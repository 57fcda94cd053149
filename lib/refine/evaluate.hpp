// The error of a field (paper section 8.3.1, Figs. 6-7): each reference image against the field's prediction at its
// direction, or (leave-one-out) each of the field's own images against its prediction from the others. The field,
// cropped and box-filtered, is held in memory (each image read once); references are streamed, a batch of threads
// at a time. Every image, field or reference, must have the size (and, unless any_kernel, the kernel) of the field's
// first.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "field/field.hpp"
#include "light/interpolation.hpp"
#include "light/rbf.hpp"
#include "mesh/triangulation.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

struct EvalOptions {
  std::string images = "images";  // the field's, <id>.exr
  Roi roi;
  int box = 1;
  Scheme scheme = Scheme::solid_angle;
  const RbfModel* rbf = nullptr;  // predict with it in place of the scheme (references only)
  bool any_kernel = false;        // references may be of another kernel (a two-level field against a narrow one)
  std::function<void(size_t done)> progress;
};

struct FieldErrors {
  std::vector<double> sse;     // per reference (or per direction of the field)
  std::vector<double> ref_ss;  // its image's sum of squares
  int width = 0, height = 0;   // the images as compared
};

FieldErrors field_errors(const Triangulation& t, const DirectionSet& refs, const std::string& ref_images,
                         const EvalOptions& opt);
FieldErrors field_errors_loo(const Triangulation& t, const EvalOptions& opt);

}  // namespace rf
