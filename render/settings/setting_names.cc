#include "render/settings/setting_names.h"

#include <stdexcept>

namespace rotorlab {

const std::vector<std::string>& camera_mode_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const CameraModeName& m : kCameraModes) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

const std::vector<std::string>& gl_backend_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const GlBackendName& b : kGlBackends) n.emplace_back(b.name);
    return n;
  }();
  return names;
}

const std::vector<std::string>& x264_presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}

const CameraModeName& camera_mode_named(const std::string& name) {
  for (const CameraModeName& m : kCameraModes) {
    if (name == m.name) return m;
  }
  throw std::invalid_argument("unknown camera mode '" + name + "'");
}

GlBackendKind gl_backend_named(const std::string& name) {
  for (const GlBackendName& b : kGlBackends) {
    if (name == b.name) return b.kind;
  }
  throw std::invalid_argument("unknown GL backend '" + name + "'");
}

const CameraModeName& camera_mode_info(CameraMode mode) {
  for (const CameraModeName& m : kCameraModes) {
    if (mode == m.mode) return m;
  }
  throw std::logic_error("a camera mode missing from kCameraModes");
}

const char* gl_backend_name(GlBackendKind kind) {
  for (const GlBackendName& b : kGlBackends) {
    if (kind == b.kind) return b.name;
  }
  return "?";
}

}  // namespace rotorlab
