#pragma once
// The arm of a scene's `arm:` section as render parts (render_settings.h), so the renderer draws it from
// the model and the trajectory's q_<joint> columns with no render configuration: per joint a part turning
// about the joint axis (its own mesh if the link names one, else a small joint knob) and, without a link
// mesh, the shipped arm link (meshes/examples/arm_link.obj, 0.40 m along +x) stretched along the offset to
// the next joint; a red ball marks the end effector; a payload (arm.payload) is a blue ball sized by its
// mass, on the last link from the row where payload_attached is 1, waiting where it is picked up before.
// Pure geometry, no GL.
#include <vector>

#include "render/settings/render_settings.h"
#include "sim/model/arm.h"

namespace rotorlab {

std::vector<PartSettings> arm_parts(const ArmConfig& arm);

}  // namespace rotorlab
