#include "field/field.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/threads.hpp"

namespace rf {

std::string image_path(const std::string& dir, int id) { return dir + "/" + std::to_string(id) + ".exr"; }

Image read_field_image(const std::string& path, const Image* like) {
  Image img = read_exr(path);
  check_finite(img, path);
  if (like) {
    if (img.width != like->width || img.height != like->height)
      throw Error(path, "",
                  "is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                      ", the other images of the field are " + std::to_string(like->width) + "x" +
                      std::to_string(like->height));
    const auto a = img.attrs.find("kernel");
    const auto b = like->attrs.find("kernel");
    if (a != img.attrs.end() && b != like->attrs.end() && a->second != b->second)
      throw Error(path, "kernel", "is " + a->second + ", the other images were taken with " + b->second);
  }
  return img;
}

Image weighted_sum(const std::vector<WeightedImage>& all_terms, int threads,
                   const std::function<void(size_t, size_t)>& progress) {
  std::vector<WeightedImage> terms;
  for (const auto& t : all_terms)
    if (t.k[0] != 0 || t.k[1] != 0 || t.k[2] != 0) terms.push_back(t);
  if (terms.empty()) throw Error("", "weights", "all weights are zero: the light does not reach the field");
  threads = std::max(1, threads);
  Image first = read_field_image(terms[0].path);
  std::vector<double> acc(first.rgb.size(), 0.0);
  Image out;
  out.width = first.width, out.height = first.height, out.attrs = first.attrs;
  out.attrs.erase("id"), out.attrs.erase("theta_rad"), out.attrs.erase("phi_rad");
  std::vector<Image> batch(threads);
  in_batches(
      terms.size(), threads,
      [&](size_t i) {  // a reader's error is rethrown in list order
        batch[i % threads] = i == 0 ? std::move(first) : read_field_image(terms[i].path, &out);
      },
      [&](size_t begin, size_t end) {
        const size_t size = acc.size();
        for (size_t t = begin; t < end; ++t) {
          const auto& k = terms[t].k;
          const float* px = batch[t - begin].rgb.data();
          for (size_t i = 0; i < size; i += 3)
            for (int c = 0; c < 3; ++c) acc[i + c] += k[c] * px[i + c];
          batch[t - begin] = Image{};
        }
        if (progress) progress(end, terms.size());
      });
  out.rgb.resize(acc.size());
  for (size_t i = 0; i < acc.size(); ++i) out.rgb[i] = static_cast<float>(acc[i]);
  return out;
}

Image crop_and_box(const Image& img, const Roi& roi_in, int box, const std::string& path) {
  Roi roi = roi_in;
  if (roi.w == 0) roi = {0, 0, img.width, img.height};
  if (roi.x < 0 || roi.y < 0 || roi.w <= 0 || roi.h <= 0 || roi.x + roi.w > img.width || roi.y + roi.h > img.height)
    throw Error(path, "roi",
                "does not fit in the " + std::to_string(img.width) + "x" + std::to_string(img.height) + " image");
  if (box < 1 || box > std::min(roi.w, roi.h))
    throw Error(path, "box",
                "is " + std::to_string(box) + "; it must be between 1 and the shorter side of the " +
                    std::to_string(roi.w) + "x" + std::to_string(roi.h) + " region analysed (a smaller --box or BOX)");
  Image out;
  out.width = roi.w / box, out.height = roi.h / box, out.attrs = img.attrs;
  out.rgb.assign(static_cast<size_t>(out.width) * out.height * 3, 0.f);
  const double inv = 1.0 / (box * box);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double s = 0;
        for (int dy = 0; dy < box; ++dy)
          for (int dx = 0; dx < box; ++dx) s += img.at(roi.x + x * box + dx, roi.y + y * box + dy)[c];
        out.at(x, y)[c] = static_cast<float>(s * inv);
      }
  return out;
}

double sse(const Image& a, const Image& b) {
  double s = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = static_cast<double>(a.rgb[i]) - b.rgb[i];
    s += d * d;
  }
  return s;
}

double sum_squares(const Image& a) {
  double s = 0;
  for (float v : a.rgb) s += static_cast<double>(v) * v;
  return s;
}

Image predict(const Lambda& l, const std::vector<Image>& field) {
  Image pred = field[0];
  for (size_t k = 0; k < pred.rgb.size(); ++k) {
    double v = 0;
    for (int c = 0; c < 3; ++c)
      if (l.v[c] >= 0) v += l.w[c] * field[l.v[c]].rgb[k];
    pred.rgb[k] = static_cast<float>(v);
  }
  return pred;
}

Image predict(const std::vector<double>& w, const std::vector<Image>& field) {
  Image pred = field[0];
  std::vector<double> acc(pred.rgb.size(), 0.0);
  for (size_t i = 0; i < field.size(); ++i)
    if (w[i] != 0)
      for (size_t k = 0; k < acc.size(); ++k) acc[k] += w[i] * field[i].rgb[k];
  for (size_t k = 0; k < acc.size(); ++k) pred.rgb[k] = static_cast<float>(acc[k]);
  return pred;
}

}  // namespace rf
