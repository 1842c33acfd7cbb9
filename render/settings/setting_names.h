#pragma once
// The names of the render settings' choices, one table each, shared by the scene's `render:` section,
// the command-line flags and the messages of the backends that use them. A new camera mode is its case
// in render/view/camera.cc and one line in kCameraModes.
#include <string>
#include <vector>

#include "render/settings/render_settings.h"

namespace rotorlab {

struct CameraModeName {
  CameraMode mode;
  const char* name;
  // The view stays put while the vehicle moves (the renderer keeps the still background), unless the
  // flight is too large to be shown whole (auto then follows, render/view/camera.h).
  bool still;
};
inline constexpr CameraModeName kCameraModes[] = {
    {CameraMode::kAuto, "auto", true},     {CameraMode::kFixed, "fixed", true}, {CameraMode::kFollow, "follow", false},
    {CameraMode::kOrbit, "orbit", false},  {CameraMode::kChase, "chase", false}, {CameraMode::kTop, "top", true},
    {CameraMode::kSide, "side", true}};

struct GlBackendName {
  GlBackendKind kind;
  const char* name;
};
inline constexpr GlBackendName kGlBackends[] = {{GlBackendKind::kOsmesa, "osmesa"}, {GlBackendKind::kEgl, "egl"}};

const std::vector<std::string>& camera_mode_names();  // in kCameraModes order
const std::vector<std::string>& gl_backend_names();   // in kGlBackends order
const std::vector<std::string>& x264_presets();       // libx264's speed presets, fastest first
// The entry of a name from the lists above (which the readers have already checked).
const CameraModeName& camera_mode_named(const std::string& name);
GlBackendKind gl_backend_named(const std::string& name);
const CameraModeName& camera_mode_info(CameraMode mode);
const char* gl_backend_name(GlBackendKind kind);

}  // namespace rotorlab
