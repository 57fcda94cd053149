#include "light/target.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/manifest.hpp"
#include "core/threads.hpp"
#include "image/exr.hpp"
#include "sphere/direction_set.hpp"
#include "sphere/lens.hpp"

namespace rf {

Projection parse_projection(const std::string& name) {
  if (name == "latlong") return Projection::latlong;
  if (name == "angular") return Projection::angular;
  if (name == "fisheye") return Projection::fisheye;
  throw Error("", "projection", "is \"" + name + "\"; expected latlong, angular or fisheye");
}

int texel_parts(const Image& map, const MapLight& how, int x, int y, TexelPart parts[2]) {
  const double W = map.width, H = map.height;
  switch (how.projection) {
    case Projection::latlong: {
      const double phi = latlong_phi(x + 0.5, W);
      const double dphi = 2 * M_PI / W;
      const double t0 = M_PI * y / H, t1 = M_PI * (y + 1) / H;
      const double c0 = std::cos(t0), c1 = std::cos(t1);
      if (t1 <= M_PI / 2 || t0 >= M_PI / 2) {
        parts[0] = {dir_from_theta_phi(0.5 * (t0 + t1), phi), dphi * (c0 - c1)};
        return 1;
      }
      parts[0] = {dir_from_theta_phi(0.5 * (t0 + M_PI / 2), phi), dphi * c0};
      parts[1] = {dir_from_theta_phi(0.5 * (M_PI / 2 + t1), phi), dphi * -c1};
      return 2;
    }
    case Projection::angular: {
      const double u = 2 * (x + 0.5) / W - 1, v = 1 - 2 * (y + 0.5) / H;
      if (std::hypot(u, v) > 1) return 0;
      double s;
      const Vec3 d = angular_dir(u, v, &s);
      parts[0] = {d, M_PI * s * (2 / W) * (2 / H)};
      return 1;
    }
    case Projection::fisheye: {
      const double cx = how.lens.cx >= 0 ? how.lens.cx : W / 2, cy = how.lens.cy >= 0 ? how.lens.cy : H / 2;
      const double R = how.lens.radius > 0 ? how.lens.radius : std::min(W, H) / 2;
      const double u = (x + 0.5 - cx) / R, v = (cy - (y + 0.5)) / R;
      if (std::hypot(u, v) > 2) return 0;  // beyond 180 degrees from the zenith: not a direction
      const FisheyeRay ray = fisheye_ray(u, v);
      parts[0] = {ray.dir, ray.sin_ratio * (M_PI / 2) / (R * R)};
      return 1;
    }
  }
  return 0;
}

namespace {

// Accumulates k over blocks of rows in a fixed partition, each block by one thread into its own sparse result,
// then adds the blocks in order: the sums are the same whatever the number of threads.
struct Block {
  std::vector<std::pair<int, Rgb>> k;
  Rgb upper{{0, 0, 0}}, dropped{{0, 0, 0}};
  double solid_angle_upper = 0;
  long texels = 0;
};

void add_lambda(const Lambda& l, const Rgb& rad_times_omega, std::vector<Rgb>& dense, std::vector<int>& touched) {
  for (int c = 0; c < 3; ++c) {
    const int v = l.v[c];
    if (v < 0 || l.w[c] == 0) continue;
    Rgb& acc = dense[v];
    if (acc[0] == 0 && acc[1] == 0 && acc[2] == 0) touched.push_back(v);
    for (int ch = 0; ch < 3; ++ch) acc[ch] += l.w[c] * rad_times_omega[ch];
  }
}

}  // namespace

void check_map_shape(const Image& map, const MapLight& how) {
  if (how.projection == Projection::angular && map.width != map.height)
    throw Error(
        "", "map",
        "an angular map must be square, this one is " + std::to_string(map.width) + "x" + std::to_string(map.height));
}

void texel_lights_in_row(const Image& map, const MapLight& how, int y, std::vector<TexelLight>& out) {
  out.clear();
  const double cr = std::cos(how.rotate_rad), sr = std::sin(how.rotate_rad);
  for (int x = 0; x < map.width; ++x) {
    TexelPart parts[2];
    const int np = texel_parts(map, how, x, y, parts);
    for (int p = 0; p < np; ++p)
      out.push_back({rotate_about_z(parts[p].dir, cr, sr), parts[p].solid_angle, map.at(x, y)});
  }
}

std::vector<double> light_per_triangle(const Locator& loc, const Image& map, const MapLight& how) {
  check_map_shape(map, how);
  const Triangulation& tri = loc.triangulation();
  std::vector<double> w(tri.tris.size(), 0.0);
  // Light between the boundary and the horizon is interpolated along the boundary edge above it (the arc rule): it
  // belongs to that edge's triangle.
  std::map<std::pair<int, int>, int> edge_triangle;
  for (size_t t = 0; t < tri.tris.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = tri.tris[t][e], b = tri.tris[t][(e + 1) % 3];
      edge_triangle[{std::min(a, b), std::max(a, b)}] = static_cast<int>(t);
    }
  std::vector<TexelLight> row;
  for (int y = 0; y < map.height; ++y) {
    texel_lights_in_row(map, how, y, row);
    for (const TexelLight& tl : row) {
      const Vec3& d = tl.dir;
      if (d.z() < 0) continue;
      int t = loc.find(d);
      if (t < 0) {
        const Lambda arc = lambda_on_arc(tri, d);
        const auto it = arc.v[1] < 0 ? edge_triangle.end()
                                     : edge_triangle.find({std::min(arc.v[0], arc.v[1]), std::max(arc.v[0], arc.v[1])});
        if (it == edge_triangle.end()) continue;
        t = it->second;
      }
      w[t] += how.scale * (static_cast<double>(tl.px[0]) + tl.px[1] + tl.px[2]) / 3 * tl.solid_angle;
    }
  }
  return w;
}

std::vector<std::vector<double>> lights_per_triangle(const Locator& loc, const std::vector<std::string>& paths,
                                                     const std::vector<double>& rotate_rad, Projection projection) {
  std::vector<Image> maps;
  for (const std::string& path : paths) {
    maps.push_back(read_exr(path));
    check_finite(maps.back(), path);
  }
  const size_t angles = rotate_rad.size();
  std::vector<std::vector<double>> out(maps.size() * angles);
  in_batches(out.size(), thread_count(), [&](size_t i) {
    MapLight how;
    how.projection = projection;
    how.rotate_rad = rotate_rad[i % angles];
    out[i] = with_file(paths[i / angles], [&] { return light_per_triangle(loc, maps[i / angles], how); });
  });
  return out;
}

LightWeights weights_for_map(const Locator& loc, Scheme scheme, const Image& map, const MapLight& how) {
  check_map_shape(map, how);
  const int n = static_cast<int>(loc.triangulation().dirs.size());
  const int rows_per_block = 4;
  const int nblocks = (map.height + rows_per_block - 1) / rows_per_block;
  std::vector<Block> blocks(nblocks);
#pragma omp parallel
  {
    std::vector<Rgb> dense(n, Rgb{{0, 0, 0}});
    std::vector<int> touched;
    std::vector<TexelLight> row;
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < nblocks; ++b) {
      Block& out = blocks[b];
      touched.clear();
      for (int y = b * rows_per_block; y < std::min(map.height, (b + 1) * rows_per_block); ++y) {
        texel_lights_in_row(map, how, y, row);
        for (const TexelLight& tl : row) {
          Rgb lw;
          for (int c = 0; c < 3; ++c) lw[c] = how.scale * tl.px[c] * tl.solid_angle;
          if (tl.dir.z() < 0) {
            for (int c = 0; c < 3; ++c) out.dropped[c] += lw[c];
            continue;
          }
          out.solid_angle_upper += tl.solid_angle;
          for (int c = 0; c < 3; ++c) out.upper[c] += lw[c];
          if (lw[0] == 0 && lw[1] == 0 && lw[2] == 0) continue;
          ++out.texels;
          add_lambda(lambda_at(loc, tl.dir, scheme), lw, dense, touched);
        }
      }
      std::sort(touched.begin(), touched.end());
      out.k.reserve(touched.size());
      for (int v : touched) out.k.emplace_back(v, dense[v]), dense[v] = Rgb{{0, 0, 0}};
    }
  }
  LightWeights lw;
  lw.k.assign(n, Rgb{{0, 0, 0}});
  for (const Block& b : blocks) {
    for (const auto& [v, k] : b.k)
      for (int c = 0; c < 3; ++c) lw.k[v][c] += k[c];
    for (int c = 0; c < 3; ++c) lw.upper[c] += b.upper[c], lw.dropped[c] += b.dropped[c];
    lw.solid_angle_upper += b.solid_angle_upper;
    lw.texels += b.texels;
  }
  return lw;
}

LightWeights weights_for_lights(const Locator& loc, Scheme scheme, const std::vector<DirectionalLight>& lights) {
  const int n = static_cast<int>(loc.triangulation().dirs.size());
  LightWeights lw;
  lw.k.assign(n, Rgb{{0, 0, 0}});
  std::vector<int> touched;
  for (const auto& l : lights) {
    if (l.dir.z() < 0) {
      for (int c = 0; c < 3; ++c) lw.dropped[c] += l.rgb[c];
      continue;
    }
    for (int c = 0; c < 3; ++c) lw.upper[c] += l.rgb[c];
    ++lw.texels;
    add_lambda(lambda_at(loc, l.dir, scheme), l.rgb, lw.k, touched);
  }
  return lw;
}

std::vector<DirectionalLight> read_lights(const std::string& path, double rotate_rad, double scale) {
  const json l = read_manifest(path, "lights");
  std::vector<DirectionalLight> lights;
  with_file(path, [&] {
    for (size_t i = 0; i < l["lights"].size(); ++i) {
      const json& e = l["lights"][i];
      const std::string f = "lights[" + std::to_string(i) + "]";
      DirectionalLight d{parse_direction(e, f), {e["rgb"][0], e["rgb"][1], e["rgb"][2]}};
      for (double c : d.rgb)
        if (!std::isfinite(c)) throw Error("", f + ".rgb", "is not finite");
      d.dir = rotate_about_z(d.dir, std::cos(rotate_rad), std::sin(rotate_rad));
      for (double& v : d.rgb) v *= scale;
      lights.push_back(d);
    }
  });
  return lights;
}

}  // namespace rf
