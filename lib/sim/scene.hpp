// The virtual rig's scenes and its small ray tracer: a fixed orthographic camera, distant extended lights with a
// kernel's profile, shadows, diffuse + GGX glossy + mirror materials, linear radiance for unit source power.
#pragma once
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "light/kernel.hpp"

namespace rf {

struct Material {
  Vec3 diffuse{0, 0, 0};   // albedo
  Vec3 f0{0, 0, 0};        // specular reflectance at normal incidence (Schlick)
  double roughness = 0.1;  // GGX alpha
  bool mirror = false;     // perfect mirror: reflects the light's radiance profile directly
};

struct Primitive {
  enum Kind { sphere, cylinder, box } kind;
  Vec3 centre;         // sphere, box: centre; cylinder: centre of the base disc
  double radius = 0;   // sphere, cylinder
  double height = 0;   // cylinder (along +z, capped)
  Vec3 half{0, 0, 0};  // box half extents (axis-aligned)
  int material = 0;
};

struct Scene {
  std::string name;
  std::vector<Primitive> prims;
  std::vector<Material> materials;
};

// bottle, board, figure, mirror-sphere, diffuse-sphere, empty
Scene make_scene(const std::string& name);
const std::vector<std::string>& scene_names();

struct Camera {
  // Looks at the origin from direction `to_camera` (orthographic), image up toward +z; half_extent: half the image
  // side in scene units.
  Vec3 to_camera = Vec3(1, 0, 0.2).normalized();  // about 11 degrees above the horizon
  double half_extent = 1.15;
};

struct RenderOptions {
  int width = 64, height = 64;
  int kernel_rings = 6;  // quadrature of the extended light
};

// The scene's linear radiance lit by `kernel` centred on `light_dir` (unit source power), one image.
Image render(const Scene& scene, const Camera& cam, const Kernel& kernel, const Vec3& light_dir,
             const RenderOptions& opt);

}  // namespace rf
