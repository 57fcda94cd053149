// The calibration's photographs (paper section 5.2): each head, aimed over the session's DMX at pan and tilt in even
// steps, lights its spot on the cloth, and the fish-eye camera at the object's place photographs it. The camera is
//   sim            the virtual rig's fish-eye, of the spot where the universe put the head (one linear photograph)
//   exec:CMD       an external camera; without exposures CMD writes the linear OpenEXR photograph $RF_OUT; with
//                  them, one 8-bit frame $RF_OUT (.png) per exposure ($RF_EXPOSURE_S, $RF_FRAME), as hdr-shoot's
//   gphoto2[:MODEL@PORT]  a real camera through libgphoto2: always a bracket
// Brackets (shots like any other: <out_dir>/<photo>/bracket.json and its frames) are merged with the fish-eye
// camera's own response (hdr-merge --calibrate of these brackets); a frame that is not square is cut to the square
// at its centre (a circular fish-eye fills the short side). Every photograph is a file: a killed run resumes at the
// first one missing, a bracket already complete is merged, not taken again; photos.json is written last.
#pragma once
#include <string>
#include <vector>

namespace rf {

struct FisheyeRequest {
  std::string out_dir;  // the photographs (<photo>.exr), their brackets and photos.json
  std::string rig = "rig.json", state = "rig-state.json", dmx = "sim", camera = "sim", lock = "rig.lock";
  double keep_alive_s = 1;  // network DMX: resend the frame this often (0: never)
  double step_deg = 10;
  double pan_from_deg = 0, pan_to_deg = 350, tilt_from_deg = 135, tilt_to_deg = 265;
  int size = 192;                   // sim and exec: the photograph's size in pixels (square)
  double lens_radius = 0.4;         // from the centre to 90 degrees, as a fraction of the photograph's side
  std::vector<double> exposures_s;  // empty: one linear photograph; else a bracket of these per photograph
  double min_exposure_s = 0.00025;  // while the shortest frame still saturates, one a quarter as long, down to this
  std::string response;             // the fish-eye camera's response (rf/response/1); "" with brackets: take only
};

// Aims, shoots and (unless only brackets are asked for) merges every photograph not yet there, then photos.json
// (rf/photos/1). Holds the rig's lock throughout.
void shoot_fisheye(const FisheyeRequest& req, const std::string& tool, const std::vector<std::string>& args);

}  // namespace rf
