// Weights k_{i,c} = integral of L_c(w) lambda_i(w) dw over the upper hemisphere (paper Eq. 4), per colour channel,
// for a target light given as an environment map or as a list of directional lights.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "light/interpolation.hpp"

namespace rf {

using Rgb = std::array<double, 3>;

enum class Projection {
  // Equirectangular, Blender's convention: the top row is the zenith, the bottom row the nadir; the centre column
  // looks along +x (phi = 0) and phi grows to the left: phi = pi - 2 pi (x + 0.5) / W. Texel solid angles exact:
  // (2 pi / W) (cos theta_top - cos theta_bottom); a row across the horizon is split there.
  latlong,
  // Debevec's angular map (light probe): square; r = |(u, v)| in the unit disc, angle pi r from the centre.
  // The centre looks along +x, image up is +z, image right is -y (the view of someone at the centre facing +x).
  angular,
  // Fish-eye as captured by the calibration camera of section 5.2: at the centre of the tent, looking up, image
  // top edge toward +y (so image right is -x). Equidistant lens (theta = (pi / 2) rho, rho = distance from the
  // centre in units of the radius at 90 degrees), the first term of Kannala and Brandt's model.
  fisheye,
};
Projection parse_projection(const std::string& name);

struct FisheyeLens {
  double cx = -1, cy = -1;  // centre in pixels (default: image centre)
  double radius = -1;       // pixels from the centre to theta = 90 degrees (default: half the shorter side)
};

struct MapLight {
  Projection projection = Projection::latlong;
  double rotate_rad = 0;  // the environment turned about the vertical axis: phi_world = phi_map + rotate
  double scale = 1;       // intensity scale
  FisheyeLens lens;
};

struct DirectionalLight {
  Vec3 dir;
  Rgb rgb;
};

// Directional lights (rf/lights/1), turned about the vertical axis by rotate_rad and scaled; every rgb finite.
std::vector<DirectionalLight> read_lights(const std::string& path, double rotate_rad, double scale);

struct LightWeights {
  std::vector<Rgb> k;            // per vertex of the triangulation
  Rgb upper{{0, 0, 0}};          // integral of L over the upper hemisphere (= sum of k, up to rounding)
  Rgb dropped{{0, 0, 0}};        // light from below the horizon, which the reflectance field cannot reproduce
  double solid_angle_upper = 0;  // steradians of map texels above the horizon (2 pi for a whole map)
  long texels = 0;               // texels (or lights) that carried light from the upper hemisphere
};

LightWeights weights_for_map(const Locator& loc, Scheme scheme, const Image& map, const MapLight& how);
LightWeights weights_for_lights(const Locator& loc, Scheme scheme, const std::vector<DirectionalLight>& lights);

// The light's energy over each triangle of T, integral of (L_r + L_g + L_b) / 3 dw, summed over the texels whose
// centre lies in it (in texel order, so the result does not depend on threads); light between T's boundary and the
// horizon belongs to the triangle of the boundary edge above it (the arc rule interpolates it from that edge's ends),
// light below the horizon to none.
std::vector<double> light_per_triangle(const Locator& loc, const Image& map, const MapLight& how);
// The same for several lights: each map of `paths` (read once, finite pixels checked; errors name the file) turned
// by each of `rotate_rad`, in that order (light i is map i / rotate_rad.size() at angle i % rotate_rad.size()), on the
// tool's threads.
std::vector<std::vector<double>> lights_per_triangle(const Locator& loc, const std::vector<std::string>& paths,
                                                     const std::vector<double>& rotate_rad, Projection projection);

// One texel of a map: its direction in the map's own frame (before rotation) and solid angle. A latlong row across
// the horizon gives two parts. Exposed for tests.
struct TexelPart {
  Vec3 dir;
  double solid_angle;
};
int texel_parts(const Image& map, const MapLight& how, int x, int y, TexelPart parts[2]);

// The texel parts of row y in order, each with its direction in the world (the map turned by how.rotate_rad), its
// solid angle and its pixel: what every sum over a map's light iterates.
struct TexelLight {
  Vec3 dir;
  double solid_angle;
  const float* px;
};
void texel_lights_in_row(const Image& map, const MapLight& how, int y, std::vector<TexelLight>& out);
// An angular map must be square.
void check_map_shape(const Image& map, const MapLight& how);

}  // namespace rf
