// Golden images of the 3D view (320x180, MSAA 4x, shadows): every preset airframe, a tilted custom layout,
// a flight with trail, reference and waypoints (on both GL backends against one baseline), and a scene with
// its own mesh parts on joints plus a world object. Regenerate with ROTORLAB_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>

#include "render/gl/frame_renderer.h"
#include "render/view/demo_flight.h"
#include "tests/render/golden_scenes.h"
#include "tests/support/golden.h"

namespace rotorlab {
namespace {

using testing::airframe_close_up;
using testing::golden_settings;
constexpr int kW = testing::kGoldenWidth_px, kH = testing::kGoldenHeight_px;

class PresetGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(PresetGolden, CloseUp) {
  EXPECT_TRUE(testing::expect_matches_golden(airframe_close_up(demo_airframe(GetParam())), "airframe_" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(AllPresets, PresetGolden,
                         ::testing::Values("quad_plus", "quad_x", "hexa_plus", "hexa_x", "octo_plus", "octo_x"));

TEST(Golden, TiltedCustomLayoutWithFastRotorsAsDiscs) {
  // A hexarotor with rotors tilted +-20 degrees about their arms and a longer rear arm pair.
  Airframe a = demo_airframe("hexa_x", 0.3);
  a.name = "custom";
  for (size_t i = 0; i < a.rotors.size(); ++i) {
    Rotor& r = a.rotors[i];
    if (r.position_m.x() < -0.1) r.position_m *= 1.3;
    r.axis = Eigen::AngleAxisd((i % 2 ? 1 : -1) * 0.35, r.position_m.normalized()) * Eigen::Vector3d::UnitZ();
  }
  EXPECT_TRUE(testing::expect_matches_golden(airframe_close_up(a, 600.0), "airframe_tilted_custom"));
}

Image flight_with_trail(GlBackendKind backend) {
  return testing::flight_with_trail(testing::flight_trail_settings(backend));
}

TEST(Golden, FlightWithShadowTrailReferenceAndWaypointsOsmesa) {
  EXPECT_TRUE(testing::expect_matches_golden(flight_with_trail(GlBackendKind::kOsmesa), "flight_trail"));
}

TEST(Golden, FlightWithShadowTrailReferenceAndWaypointsEglSameBaseline) {
  if (testing::updating_goldens()) GTEST_SKIP() << "the OSMesa test writes the shared baseline";
  EXPECT_TRUE(testing::expect_matches_golden(flight_with_trail(GlBackendKind::kEgl), "flight_trail"));
}

TEST(Golden, OrthographicTopAndSideViews) {
  // Top: looking straight down (image up = +y); side: looking along +y from far away (sky above the ground line).
  const TrajectorySampler traj(demo_flight_table({}), "demo");
  FrameRenderer r(golden_settings(), demo_airframe("quad_x"), traj);
  CameraPose top;
  top.orthographic = true;
  top.eye_m = {-1.5, 0.5, 30.0};
  top.target_m = {-1.5, 0.5, 0.0};
  top.up = Eigen::Vector3d::UnitY();
  top.ortho_half_height_m = 2.8;
  CameraPose side = top;
  side.eye_m = {-1.5, -40.0, 1.2};
  side.target_m = {-1.5, 0.0, 1.2};
  side.up = Eigen::Vector3d::UnitZ();
  side.ortho_half_height_m = 1.6;
  Image im;
  r.render(8.0, top, kW, kH, im);
  EXPECT_TRUE(testing::expect_matches_golden(im, "flight_ortho_top"));
  r.render(8.0, side, kW, kH, im);
  EXPECT_TRUE(testing::expect_matches_golden(im, "flight_ortho_side"));
}

TEST(Golden, WindowCleanerRigOnAJointWithAWall) {
  // The scene's own meshes: an arm link under the body on the joint column "arm", a brush at its end,
  // and a wall (world box) in front of the airframe.
  DemoFlightOptions o;
  o.joint_column = "arm";
  const TrajectorySampler traj(demo_flight_table(o), "demo");
  RenderSettings s = golden_settings();
  s.scene_dir = ROTORLAB_SOURCE_DIR "/meshes/examples";
  PartSettings link;
  link.name = "link";
  link.mesh_file = "arm_link.obj";
  link.position_m = {0.0, 0.0, -0.06};
  link.joint_column = "arm";
  link.color_rgb = {0.95, 0.85, 0.2};
  PartSettings brush;
  brush.name = "brush";
  brush.parent = "link";
  brush.mesh_file = "brush.obj";
  brush.position_m = {0.40, 0.0, 0.0};
  brush.color_rgb = {0.2, 0.75, 0.8};
  s.parts = {link, brush};
  Obstacle wall;
  wall.position_m = {-2.0, 2.6, 1.0};
  wall.size_m = {3.0, 0.1, 2.0};
  wall.color_rgb = {0.75, 0.55, 0.45};
  s.world = {wall};
  s.trail = false;
  FrameRenderer r(s, demo_airframe("quad_x"), traj);
  const PoseSample pose = traj.at(4.2);
  CameraPose c;
  c.eye_m = pose.position_m + Eigen::Vector3d(-1.2, -1.6, 0.7);
  c.target_m = pose.position_m - Eigen::Vector3d(0, 0, 0.15);
  c.fov_deg = 45.0;
  Image im;
  r.render(4.2, c, kW, kH, im);
  EXPECT_TRUE(testing::expect_matches_golden(im, "parts_window_cleaner"));
}

}  // namespace
}  // namespace rotorlab
