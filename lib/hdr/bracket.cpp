#include "hdr/bracket.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"
#include "image/jpeg.hpp"
#include "image/tiff.hpp"

namespace rf {

bool bracket_complete(const std::string& path) {
  if (!file_exists(path)) return false;
  try {
    const Bracket b = read_bracket(path);
    for (const auto& f : b.frames)
      if (!file_exists(f.file)) return false;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Bracket read_bracket(const std::string& path) {
  Bracket b;
  b.doc = read_manifest(path, "bracket");
  for (const auto& f : b.doc["frames"])
    b.frames.push_back({f["file"], f["exposure_s"], f.value("label", std::string())});
  return b;
}

namespace {
std::string extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}  // namespace

bool is_linear_frame(const std::string& path) {
  const std::string ext = extension(path);
  return ext == "exr" || ext == "tif" || ext == "tiff" || (ext == "png" && png_is_16bit(path));
}

Image read_linear_frame(const std::string& path, double* saturation) {
  if (extension(path) == "exr") {
    Image img = read_exr(path);
    check_finite(img, path);
    *saturation = INFINITY;
    return img;
  }
  *saturation = 1;
  const std::string ext = extension(path);
  return ext == "tif" || ext == "tiff" ? read_tiff16_linear(path) : read_png16_linear(path);
}

Image8 read_frame(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == "png") {
    if (png_is_16bit(path))
      throw Error(path, "", "is a 16-bit (linear) PNG among 8-bit frames; a bracket is all 8-bit or all linear");
    return read_png(path);
  }
  if (ext == "jpg" || ext == "jpeg") return read_jpeg8(path);
  throw Error(path, "", "is not a frame hdr-merge reads (8-bit .png or .jpg; linear: 16-bit .png or .tif, .exr)");
}

Image merge_bracket(const std::string& path, const Bracket& b, const Response& r, double scale, MergeStats* st) {
  Image img;
  if (!b.frames.empty() && is_linear_frame(b.frames[0].file)) {
    std::vector<Image> values;
    std::vector<double> sat;
    for (const auto& f : b.frames) {
      if (!is_linear_frame(f.file))
        throw Error(f.file, "", "is 8-bit, the bracket's first frame linear: do not mix them");
      double s = 0;
      values.push_back(read_linear_frame(f.file, &s));
      sat.push_back(s);
      if (values.back().width != values[0].width || values.back().height != values[0].height)
        throw Error(f.file, "", "is not the size of the bracket's first frame");
    }
    std::vector<LinearFrame> lf;
    for (size_t i = 0; i < values.size(); ++i) lf.push_back({&values[i], b.frames[i].exposure_s, sat[i]});
    img = merge_linear(lf, st);
  } else {
    std::vector<Image8> codes;
    for (const auto& f : b.frames) {
      codes.push_back(read_frame(f.file));
      if (codes.back().width != codes[0].width || codes.back().height != codes[0].height)
        throw Error(f.file, "", "is not the size of the bracket's first frame");
    }
    std::vector<Frame> frames;
    for (size_t i = 0; i < codes.size(); ++i) frames.push_back({&codes[i], b.frames[i].exposure_s});
    img = merge_robertson(frames, r, st);
  }
  if (scale != 1)
    for (float& v : img.rgb) v = static_cast<float>(v / scale);
  const json& d = b.doc;
  if (d.contains("theta_rad")) img.attrs["theta_rad"] = attr_number(d["theta_rad"]);
  if (d.contains("phi_rad")) img.attrs["phi_rad"] = attr_number(d["phi_rad"]);
  if (d.contains("kernel")) img.attrs["kernel"] = d["kernel"];
  img.attrs["camera"] = d["camera"];
  img.attrs["bracket"] = path;
  img.attrs["saturated_pixels"] = std::to_string(st->saturated);
  img.attrs["underexposed_pixels"] = std::to_string(st->underexposed);
  return img;
}

json response_to_json(const Calibration& cal, int brackets) {
  json inv = json::array();
  for (const auto& ch : cal.response.inv) inv.push_back(std::vector<double>(ch.begin(), ch.end()));
  return {{"schema", "rf/response/1"},    {"inverse", inv},
          {"normalised_at", 128},         {"iterations", cal.iterations},
          {"converged", cal.converged},   {"change", cal.change},
          {"smoothness", cal.smoothness}, {"codes_seen", cal.codes_seen},
          {"brackets", brackets}};
}

Response read_response(const std::string& path) {
  const json doc = read_manifest(path, "response");
  Response r;
  for (int c = 0; c < 3; ++c)
    for (int z = 0; z < kCodes; ++z) r.inv[c][z] = doc["inverse"][c][z];
  // a response maps brighter codes to more light: never decreasing, and rising from code 0 to code 255
  for (int c = 0; c < 3; ++c) {
    for (int z = 1; z < kCodes; ++z)
      if (!(r.inv[c][z] >= r.inv[c][z - 1]))
        throw Error(path, "inverse[" + std::to_string(c) + "][" + std::to_string(z) + "]",
                    "is below code " + std::to_string(z - 1) +
                        "'s: a camera response never decreases (run hdr-merge --calibrate again)");
    if (!(r.inv[c][kCodes - 1] > r.inv[c][0]))
      throw Error(path, "inverse[" + std::to_string(c) + "]",
                  "is flat: every code gives the same light (run hdr-merge --calibrate again)");
  }
  return r;
}

bool equal_ratios(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  if (t.size() < 3) return false;
  const double r0 = t[1] / t[0];
  for (size_t i = 2; i < t.size(); ++i)
    if (std::abs(t[i] / t[i - 1] / r0 - 1) > 0.01) return false;
  return true;
}

}  // namespace rf
