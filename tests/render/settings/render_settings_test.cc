#include "render/settings/render_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "render/settings/render_overrides.h"
#include "sim/loader/scene_world.h"

namespace rotorlab {
namespace {

const std::string kDataDir = std::string(ROTORLAB_SOURCE_DIR) + "/tests/data/render_scenes";
constexpr double kPi = 3.14159265358979323846;

// The render section and the world, as a scene load reads them (the world is the scene layer's).
RenderSettings parse_root(const YamlSection& root) {
  RenderSettings r = parse_render_settings(
      root.has("render") ? root.child("render") : YamlSection(YAML::Node(), "scene.yaml", "render"), kDataDir);
  r.world = read_world(root, kDataDir).obstacles;
  return r;
}

RenderSettings parse_text(const std::string& yaml) { return parse_root(YamlSection(YAML::Load(yaml), "scene.yaml", "")); }

std::string error_of(const std::string& yaml) {
  try {
    parse_text(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RenderSettings, AbsentSectionGivesDefaults) {
  const RenderSettings r = parse_text("airframe: {}\n");
  EXPECT_EQ(r.width_px, 1280);
  EXPECT_EQ(r.height_px, 720);
  EXPECT_EQ(r.fps, 30.0);
  EXPECT_EQ(r.crf, 22);
  EXPECT_EQ(r.x264_preset, "superfast");
  EXPECT_EQ(r.msaa_samples, 4);
  EXPECT_TRUE(r.shadows && r.hud && r.trail && r.reference_path);
  EXPECT_TRUE(std::isnan(r.start_s) && std::isnan(r.end_s));
  EXPECT_TRUE(r.world_axes);
  EXPECT_EQ(r.world_axes_length_m, 0.5);
  EXPECT_FALSE(r.world_axes_position_m.has_value());  // beside the flight
  EXPECT_EQ(r.camera.mode, CameraMode::kAuto);
  EXPECT_EQ(r.scene_dir, kDataDir);
}

TEST(RenderSettings, ReadsEveryKey) {
  const RenderSettings r = parse_root(load_yaml_file(kDataDir + "/full.yaml"));
  EXPECT_EQ(r.width_px, 640);
  EXPECT_EQ(r.height_px, 360);
  EXPECT_EQ(r.fps, 25.0);
  EXPECT_EQ(r.playback_speed, 0.5);
  EXPECT_EQ(r.start_s, 1.5);
  EXPECT_EQ(r.end_s, 9.0);
  EXPECT_EQ(r.crf, 18);
  EXPECT_EQ(r.x264_preset, "medium");
  EXPECT_EQ(r.backend, GlBackendKind::kEgl);
  EXPECT_EQ(r.msaa_samples, 8);
  EXPECT_FALSE(r.shadows || r.hud || r.trail || r.reference_path);
  EXPECT_TRUE(r.body_axes && r.hide_default_airframe);
  EXPECT_EQ(r.title, "Lab 3: hover");
  EXPECT_EQ(r.camera.mode, CameraMode::kFollow);
  EXPECT_EQ(r.camera.position_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.camera.target_m, Eigen::Vector3d(0, 0, 0.5));
  EXPECT_EQ(r.camera.fov_deg, 60.0);
  EXPECT_EQ(r.camera.distance_m, 5.0);
  EXPECT_EQ(r.camera.height_m, 2.0);
  EXPECT_EQ(r.camera.orbit_period_s, 12.0);

  ASSERT_EQ(r.world.size(), 2u);
  EXPECT_EQ(r.world[0].shape, WorldShape::kBox);
  EXPECT_EQ(r.world[0].size_m, Eigen::Vector3d(0.1, 4, 2));
  EXPECT_NEAR(r.world[0].roll_pitch_yaw_rad.z(), kPi / 2, 1e-12);
  EXPECT_EQ(r.world[1].shape, WorldShape::kMesh);  // implied by `mesh:`
  EXPECT_TRUE(std::filesystem::equivalent(r.world[1].mesh_file, kDataDir + "/cube.obj"));
  EXPECT_EQ(r.world[1].color_rgb, Eigen::Vector3d(0.2, 0.6, 0.2));

  ASSERT_EQ(r.parts.size(), 2u);
  EXPECT_EQ(r.parts[0].name, "base");
  EXPECT_EQ(r.parts[0].scale, 0.1);
  EXPECT_EQ(r.parts[0].parent, "");
  EXPECT_EQ(r.parts[1].parent, "base");
  EXPECT_EQ(r.parts[1].joint_column, "q1");
  EXPECT_EQ(r.parts[1].joint_axis, Eigen::Vector3d(0, 0, 1));  // normalised
  EXPECT_EQ(r.parts[1].roll_pitch_yaw_rad, Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(RenderSettings, MeshesAlsoResolveFromTheProjectMeshFolder) {
  // A name the scene's folder does not have comes from the project's meshes/.
  const RenderSettings from_project = parse_text("render:\n  world:\n    - {mesh: box.obj}\n");
  EXPECT_TRUE(std::filesystem::equivalent(from_project.world[0].mesh_file, ROTORLAB_SOURCE_DIR "/meshes/box.obj"));
  // An absolute path is taken as is.
  const std::string abs = kDataDir + "/cube.obj";
  const RenderSettings r = parse_text("render:\n  world:\n    - {mesh: \"" + abs + "\"}\n");
  EXPECT_EQ(r.world[0].mesh_file, abs);
}

TEST(RenderSettings, WorldAxesCanBeHiddenOrResized) {
  EXPECT_FALSE(parse_text("render:\n  world_axes: {show: false}\n").world_axes);
  const RenderSettings r = parse_text("render:\n  world_axes: {length_m: 0.25}\n");
  EXPECT_TRUE(r.world_axes);
  EXPECT_EQ(r.world_axes_length_m, 0.25);
}

TEST(RenderSettings, TrailRadiusIsOptional) {
  EXPECT_FALSE(parse_text("render:\n  trail: true\n").trail_radius_m);
  EXPECT_EQ(parse_text("render:\n  trail_radius_m: 0.006\n").trail_radius_m, 0.006);
}

TEST(RenderSettings, AaNamesAModeAndMsaaIsItsOlderSpelling) {
  const RenderSettings fxaa = parse_text("render:\n  aa: fxaa\n");
  EXPECT_TRUE(fxaa.fxaa);
  EXPECT_LE(fxaa.msaa_samples, 1);
  const RenderSettings whole = parse_text("render:\n  aa: msaa4-whole-frame\n");
  EXPECT_EQ(whole.msaa_samples, 4);
  EXPECT_TRUE(whole.msaa_whole_frame);
  const RenderSettings msaa = parse_text("render:\n  msaa: 2\n");
  EXPECT_EQ(aa_mode_name(msaa), "msaa2");
}

TEST(RenderSettings, SlowSegmentsAreReadInTimeOrder) {
  const RenderSettings r = parse_text(
      "render:\n  speed: 2\n  slow:\n    - {from_s: 12, to_s: 14, speed: 0.25}\n    - {from_s: 8, to_s: 12, speed: 0.5}\n");
  EXPECT_EQ(r.playback_speed, 2.0);
  ASSERT_EQ(r.speed_segments.size(), 2u);
  EXPECT_EQ(r.speed_segments[0].from_s, 8.0);  // segments that touch (8..12, 12..14) are fine
  EXPECT_EQ(r.speed_segments[0].to_s, 12.0);
  EXPECT_EQ(r.speed_segments[0].speed, 0.5);
  EXPECT_EQ(r.speed_segments[1].from_s, 12.0);
  EXPECT_EQ(r.speed_segments[1].speed, 0.25);
  // The speed at t: the segment's on [from, to), the base speed elsewhere.
  EXPECT_EQ(playback_speed_at(r.playback_speed, r.speed_segments, 7.999), 2.0);
  EXPECT_EQ(playback_speed_at(r.playback_speed, r.speed_segments, 8.0), 0.5);
  EXPECT_EQ(playback_speed_at(r.playback_speed, r.speed_segments, 12.0), 0.25);
  EXPECT_EQ(playback_speed_at(r.playback_speed, r.speed_segments, 14.0), 2.0);
}

struct BadCase {
  std::string yaml;
  std::vector<std::string> expected;  // substrings of the message
};

class RenderSettingsErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(RenderSettingsErrors, NameFileLineFieldAndWhatIsAllowed) {
  const std::string message = error_of(GetParam().yaml);
  for (const auto& piece : GetParam().expected) EXPECT_NE(message.find(piece), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RenderSettingsErrors,
    ::testing::Values(
        BadCase{"render:\n  widht: 640\n", {"scene.yaml:2: field 'render.widht'", "did you mean 'width'"}},
        BadCase{"render:\n  width: 641\n", {"scene.yaml:2: field 'render.width'", "even"}},
        BadCase{"render:\n  height: 0\n", {"field 'render.height'", "between 2 and"}},
        BadCase{"render:\n  width: wide\n", {"field 'render.width'", "integer"}},
        BadCase{"render:\n  fps: -30\n", {"field 'render.fps'", "> 0"}},
        BadCase{"render:\n  speed: 0\n", {"field 'render.speed'", "> 0"}},
        BadCase{"render:\n  start_s: 5\n  end_s: 2\n", {"scene.yaml:3: field 'render.end_s'", "after start_s"}},
        BadCase{"render:\n  crf: 52\n", {"field 'render.crf'", "0..51"}},
        BadCase{"render:\n  preset: veryfats\n", {"field 'render.preset'", "did you mean 'veryfast'", "ultrafast"}},
        BadCase{"render:\n  gl: opengl\n", {"field 'render.gl'", "osmesa, egl"}},
        BadCase{"render:\n  msaa: 3\n", {"field 'render.msaa'", "0, 1, 2, 4, 8"}},
        BadCase{"render:\n  aa: smaa\n", {"scene.yaml:2: field 'render.aa'", "none, fxaa, msaa2"}},
        BadCase{"render:\n  aa: fxaa\n  msaa: 4\n", {"field 'render.aa'", "not both"}},
        BadCase{"render:\n  hud: maybe\n", {"field 'render.hud'", "true or false"}},
        BadCase{"render:\n  world_axes:\n    lenght_m: 2\n",
                {"scene.yaml:3: field 'render.world_axes.lenght_m'", "did you mean 'length_m'"}},
        BadCase{"render:\n  slow:\n    - {from_s: 10, to_s: 8, speed: 0.5}\n",
                {"scene.yaml:3: field 'render.slow[0]'", "10:8@0.5 ends before it starts", "FROM < TO"}},
        BadCase{"render:\n  slow:\n    - {from_s: 2, to_s: 6, speed: 0.5}\n    - {from_s: 5, to_s: 9, speed: 2}\n",
                {"scene.yaml:4: field 'render.slow[1].from_s'", "5:9@2 overlaps slow[0] 2:6@0.5"}},
        BadCase{"render:\n  slow:\n    - {from_s: 2, to_s: 6, speed: 0}\n", {"scene.yaml:3", "0.01 .. 100", "got 0"}},
        BadCase{"render:\n  slow:\n    - {from_s: 2, to: 6, speed: 0.5}\n", {"scene.yaml:3", "did you mean 'to_s'"}},
        BadCase{"render:\n  world_axes: {length_m: 0}\n", {"field 'render.world_axes.length_m'", "> 0"}},
        BadCase{"render:\n  trail_radius_m: 0\n", {"scene.yaml:2: field 'render.trail_radius_m'", "> 0"}},
        BadCase{"render:\n  trail_radius_m: 2\n", {"field 'render.trail_radius_m'", "at most 1 m"}},
        BadCase{"render:\n  world_axes: {show: no_thanks}\n", {"field 'render.world_axes.show'", "true or false"}},
        BadCase{"render:\n  camera:\n    mode: folow\n", {"scene.yaml:3: field 'render.camera.mode'",
                                                        "did you mean 'follow'", "orbit"}},
        BadCase{"render:\n  camera:\n    fov_dg: 40\n", {"field 'render.camera.fov_dg'", "did you mean 'fov_deg'"}},
        BadCase{"render:\n  camera:\n    fov_deg: 180\n", {"field 'render.camera.fov_deg'", "between 5 and 150"}},
        BadCase{"render:\n  camera: {mode: fixed, position_m: [1, 1, 1], target_m: [1, 1, 1]}\n",
                {"field 'render.camera.target_m'", "differ"}},
        BadCase{"render:\n  camera:\n    distance_m: [1, 2]\n", {"field 'render.camera.distance_m'", "number"}},
        BadCase{"render:\n  world:\n    - {shape: sphere}\n", {"field 'render.world[0].shape'", "box, plane, mesh"}},
        BadCase{"render:\n  world:\n    - {size_m: [1, 0, 1]}\n", {"field 'render.world[0].size_m'", "> 0"}},
        BadCase{"render:\n  world:\n    - {shape: box, mesh: cube.obj}\n", {"field 'render.world[0].mesh'", "unknown"}},
        BadCase{"render:\n  world:\n    - {color: [1.2, 0, 0]}\n", {"field 'render.world[0].color'", "[0, 1]"}},
        BadCase{"render:\n  world:\n    - {color: [1, 0]}\n", {"field 'render.world[0].color'", "3 numbers"}},
        BadCase{"render:\n  world:\n    - {mesh: missing.obj}\n",
                {"field 'render.world[0].mesh'", "not found", "render_scenes/missing.obj", "meshes/missing.obj"}},
        BadCase{"render:\n  world:\n    - {roll_pitch_yaw_deg: [0, 0, 1], roll_pitch_yaw: [0, 0, 1]}\n",
                {"field 'render.world[0].roll_pitch_yaw_deg'", "not both"}},
        BadCase{"render:\n  parts:\n    - {mesh: cube.obj}\n", {"field 'render.parts[0].name'", "required"}},
        BadCase{"render:\n  parts:\n    - {name: a, mesh: cube.obj}\n    - {name: a, mesh: cube.obj}\n",
                {"scene.yaml:4: field 'render.parts[1].name'", "already used by parts[0]"}},
        BadCase{"render:\n  parts:\n    - {name: arm, mesh: cube.obj}\n    - {name: b, mesh: cube.obj, parent: amr}\n",
                {"field 'render.parts[1].parent'", "no part is named 'amr'", "did you mean 'arm'"}},
        BadCase{"render:\n  parts:\n    - {name: a, mesh: cube.obj, parent: b}\n    - {name: b, mesh: cube.obj, parent: a}\n",
                {"field 'render.parts[0].parent'", "loop"}},
        BadCase{"render:\n  parts:\n    - {name: a, mesh: cube.obj, joint_axis: [0, 0, 0]}\n",
                {"field 'render.parts[0].joint_axis'", "must not be [0, 0, 0]"}},
        BadCase{"render:\n  parts:\n    - {name: a, mesh: cube.obj, scale: 0}\n", {"field 'render.parts[0].scale'", "> 0"}},
        BadCase{"render:\n  parts: {name: a}\n", {"field 'render.parts'", "list"}},
        BadCase{"render: 42\n", {"field 'render'", "expected a map"}}));

}  // namespace
}  // namespace rotorlab
