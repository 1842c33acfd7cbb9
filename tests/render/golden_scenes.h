#pragma once
// The scenes of the 3D-view golden images, shared by golden_frames_test.cc (the baselines) and
// golden_sensitivity_test.cc (perturbed variants that the check must reject).
#include "render/gl/frame_renderer.h"
#include "render/view/demo_flight.h"

namespace rotorlab {
namespace testing {

constexpr int kGoldenWidth_px = 320, kGoldenHeight_px = 180;

inline RenderSettings golden_settings(GlBackendKind backend = GlBackendKind::kOsmesa) {
  RenderSettings s;
  s.backend = backend;
  s.width_px = kGoldenWidth_px;
  s.height_px = kGoldenHeight_px;
  s.msaa_samples = 4;
  s.shadows = true;
  return s;
}

// A three-quarter close-up of an airframe hovering at 1 m, slightly banked; slow rotors show their blades.
inline Image airframe_close_up(const Airframe& airframe, double rotor_speed_rad_s = 2.0) {
  const Eigen::Vector3d hover(1.5, 1.0, 1.0);  // away from the world axes at the origin
  const TrajectorySampler traj(
      hover_table(hover, {0.08, -0.05, 0.3}, int(airframe.rotors.size()), rotor_speed_rad_s), "hover");
  FrameRenderer r(golden_settings(), airframe, traj);
  CameraPose c;
  const double size_m = airframe.arm_length_m > 0 ? airframe.arm_length_m / 0.25 : 1.0;
  c.eye_m = hover + size_m * Eigen::Vector3d(-0.75, -1.0, 0.75);
  c.target_m = hover - Eigen::Vector3d(0, 0, 0.05 * size_m);
  c.fov_deg = 40.0;
  Image im;
  r.render(0.5, c, kGoldenWidth_px, kGoldenHeight_px, im);
  return im;
}

// The demo flight at 7 s with trail, reference path, waypoints and body axes, from behind and above.
inline Image flight_with_trail(const RenderSettings& settings, const Airframe& airframe = demo_airframe("quad_x")) {
  const TrajectorySampler traj(demo_flight_table({}), "demo");
  FrameRenderer r(settings, airframe, traj);
  CameraPose c;
  c.eye_m = {-5.5, -5.0, 4.0};
  c.target_m = {-1.5, 0.3, 0.8};
  Image im;
  r.render(7.0, c, kGoldenWidth_px, kGoldenHeight_px, im);
  return im;
}

inline RenderSettings flight_trail_settings(GlBackendKind backend = GlBackendKind::kOsmesa) {
  RenderSettings s = golden_settings(backend);
  s.body_axes = true;
  return s;
}

}  // namespace testing
}  // namespace rotorlab
