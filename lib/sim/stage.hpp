// The virtual rig's hidden geometry (paper section 5, Fig. 1): a tent (a dome of cloth over a dark floor), the object
// at the origin, moving heads beside it whose beams make a bright spot on the cloth, the light the object sees.
// The tools never read this truth except to simulate: calibration (section 5.2) recovers it from the fish-eye
// camera's photographs, and the tests compare.
#pragma once
#include <string>
#include <vector>

#include "image/exr.hpp"
#include "sphere/direction.hpp"

namespace rf {

struct HeadPose {
  std::string name;
  Vec3 position;               // metres; the object is at the origin, z up
  double yaw_rad = 0;          // the azimuth pan 0 turns the head's front to
  double pan_range_deg = 430;  // nominal ranges of the DMX values (JB-Lighting Varyscan P3)
  double tilt_range_deg = 270;
  double beam_half_angle_rad = 2.0 * M_PI / 180;  // the narrow spot's cone
  double intensity = 1;                           // beam intensity (W/sr), uniform within the cone
};

struct Stage {
  Vec3 dome_centre{0.3, -0.2, -0.5};  // the cloth: a sphere around (not centred on) the object ...
  double dome_radius = 2.5;
  double floor_z = -0.5;  // ... cut by a dark floor
  std::vector<HeadPose> heads;
};

// The irradiance the virtual rig's camera counts as 1 (a typical spot's): its images are the scene lit by the
// spot's direction, times the spot's irradiance over this.
constexpr double kStageUnitIrradiance = 2.5e-4;

// Two heads on the floor either side of the object, turned differently: the truth the tests recover.
Stage hidden_stage();

// Beam of a head at (pan, tilt) in degrees of its nominal range: tilt = half the range points straight up, tilting
// further leans the beam toward the head's front (pan turns the front about z: azimuth yaw + pan).
Vec3 beam_dir(const HeadPose& h, double pan_deg, double tilt_deg);

struct Spot {
  bool on_cloth = false;  // false: the beam hits the floor
  Vec3 point;             // where the beam axis meets the cloth
  Vec3 dir;               // the light direction the object sees: the irradiance-weighted mean direction of
                          // the spot (unit, from the object)
  double irradiance = 0;  // at the object, from the whole spot (Lambertian cloth, albedo 1)
};
Spot spot(const Stage& s, int head, double pan_deg, double tilt_deg);

// The calibration camera (section 5.2): a fish-eye at the object looking up, equidistant, image top toward +y (the
// weights tool's "fisheye" projection), 90 degrees at 0.4 x the size from the centre, so that it sees 22 degrees
// below the horizon; each pixel the cloth's radiance in that direction (4 x 4 samples), with the head's spot.
constexpr double kFisheyeRadiusFraction = 0.4;
Image fisheye_photo(const Stage& s, int head, double pan_deg, double tilt_deg, int size);

}  // namespace rf
