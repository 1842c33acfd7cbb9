#pragma once
// Where the distance fog (shaders::kLighting: smoothstep from the fog's start) is exactly zero, so that the
// programs compiled without it give the same pixels there for less work: on a CPU rasteriser the fog is
// about a quarter of the ground's shading, which covers most of a frame.
#include <Eigen/Core>
#include <vector>

#include "render/image/image.h"

namespace rotorlab {

// The frame's rows (GL rows, full width) in which the ground plane z = ground_z is seen nearer than
// fog_start_m in view depth at every pixel: the ground shader's fog is zero there. Empty when there are none.
// The inverse view depth of a plane is linear across the screen, so each row's smallest is at one of its
// ends; a margin of a row and a thousandth of the depth keeps rounding on the fogged side.
PixelRect rows_before_fog(const Eigen::Matrix4f& view_proj, float ground_z, float fog_start_m, int width_px,
                          int height_px);

// Whether every point of boxes with these corners (in the world) is nearer than fog_start_m to eye_m: the
// meshes' fog, by distance, is zero then.
bool all_before_fog(const std::vector<Eigen::Vector3f>& corners, const Eigen::Vector3f& eye_m, float fog_start_m);

}  // namespace rotorlab
