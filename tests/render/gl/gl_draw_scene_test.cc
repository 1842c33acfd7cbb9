// Scene assembly at time t: propeller angles and blur, the trail up to t, parts on joints. No GL needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "render/view/demo_flight.h"
#include "render/view/draw_scene.h"
#include "sim/loader/scene_world.h"

namespace rotorlab {
namespace {

struct Fixture {
  std::vector<MeshData> meshes;
  DrawScene::AddMesh add() {
    return [this](const MeshData& m) {
      meshes.push_back(m);
      return int(meshes.size()) - 1;
    };
  }
};

int count_instances(const std::vector<Batch>& batches, int mesh) {
  int n = 0;
  for (const auto& b : batches) n += b.mesh == mesh ? int(b.instances.size()) : 0;
  return n;
}

// The world x axis: the red arrow (base, and its tip from the base: the arrow mesh's +z unit, scaled).
struct Arrow {
  Eigen::Vector3f base_m, tip_m;
};
std::vector<Arrow> world_x_axes(const FrameBatches& batches) {
  std::vector<Arrow> arrows;
  for (const auto& b : batches.opaque) {
    for (const auto& i : b.instances) {
      const bool red = std::abs(i.color_rgba.x() - 0.86f) < 1e-6f && std::abs(i.color_rgba.y() - 0.16f) < 1e-6f;  // not the front arms'
      if (red) arrows.push_back({i.model.col(3).head<3>(), i.model.col(2).head<3>()});
    }
  }
  return arrows;
}

TEST(DrawScene, WorldAxesFollowTheirLengthAndPlaceAndCanBeHidden) {
  const TrajectorySampler traj(hover_table({3, 3, 1}, {0, 0, 0}, 4, 600.0), "hover");
  Fixture f;
  RenderSettings settings;
  settings.trail = false;
  settings.reference_path = false;
  FrameBatches batches;
  settings.world_axes_length_m = 2.5;
  settings.world_axes_position_m = Eigen::Vector3d(1, 2, 0);
  DrawScene(settings, demo_airframe("quad_x"), traj, f.add()).batches_at(0.5, {-3, -3, 2}, batches);
  const auto axes = world_x_axes(batches);
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_TRUE(axes[0].tip_m.isApprox(Eigen::Vector3f(2.5f, 0, 0), 1e-5f)) << axes[0].tip_m.transpose();
  EXPECT_TRUE(axes[0].base_m.isApprox(Eigen::Vector3f(1, 2, 0), 1e-5f)) << axes[0].base_m.transpose();
  settings.world_axes = false;
  DrawScene(settings, demo_airframe("quad_x"), traj, f.add()).batches_at(0.5, {-3, -3, 2}, batches);
  EXPECT_TRUE(world_x_axes(batches).empty());
}

TEST(DrawScene, WorldAxesStandBesideTheFlightAndWaypointsOnTheGroundSoNeitherCoversTheVehicle) {
  // A hover over the origin (where the axes used to stand, through the airframe) and a flight past it.
  Fixture f;
  RenderSettings settings;
  for (const TrajectoryTable& table : {hover_table({0, 0, 1}, {0, 0, 0}, 4, 600.0), demo_flight_table({})}) {
    const TrajectorySampler traj(table, "flight");
    const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
    FrameBatches batches;
    scene.batches_at(1.0, {-3, -3, 2}, batches);
    const auto axes = world_x_axes(batches);
    ASSERT_EQ(axes.size(), 1u);
    EXPECT_NEAR(axes[0].base_m.z(), 0.0f, 1e-6f) << "on the ground";
    EXPECT_NEAR(axes[0].tip_m.norm(), 0.5f, 1e-5f) << "half a metre by default";
    const double r = scene.airframe_model().radius_m;
    for (const Eigen::Vector3d& p : traj.path_m()) {  // the axes' base clear of the airframe's disc and a margin
      const Eigen::Vector2d d = p.head<2>() - axes[0].base_m.head<2>().cast<double>();
      ASSERT_GT(std::max(std::abs(d.x()), std::abs(d.y())), r + 0.25) << p.transpose();
    }
  }
  // Waypoints: flat dots on the ground under each, never at the waypoint the airframe flies through.
  TrajectoryTable table({"t", "x", "y", "z", "roll", "pitch", "yaw", "x_ref", "y_ref", "z_ref"});
  table.append({0, 1, 2, 1.5, 0, 0, 0, 1, 2, 1.5});
  table.append({2, 1, 2, 1.5, 0, 0, 0, 1, 2, 1.5});
  const TrajectorySampler traj(table, "waypoint");
  FrameBatches batches;
  DrawScene(settings, demo_airframe("quad_x"), traj, f.add()).batches_at(1.0, {-3, -3, 2}, batches);
  int dots = 0;
  for (const auto& b : batches.opaque) {
    for (const auto& i : b.instances) {
      const bool violet = std::abs(i.color_rgba.x() - 0.70f) < 1e-6f && std::abs(i.color_rgba.z() - 0.98f) < 1e-6f;
      if (!violet) continue;
      ++dots;
      EXPECT_TRUE(i.model.col(3).head<2>().isApprox(Eigen::Vector2f(1, 2), 1e-6f));
      EXPECT_LT(i.model.col(3).z(), 0.01f) << "on the ground";
      EXPECT_LT(i.model.col(2).norm(), 0.01f) << "flat";
    }
  }
  EXPECT_EQ(dots, 1);
}

// Instances in the wind arrow's cyan.
std::vector<Eigen::Matrix4f> wind_arrows(const FrameBatches& batches) {
  std::vector<Eigen::Matrix4f> arrows;
  for (const auto& b : batches.opaque) {
    for (const auto& i : b.instances) {
      if (std::abs(i.color_rgba.x() - 0.10f) < 1e-6f && std::abs(i.color_rgba.z() - 0.86f) < 1e-6f) arrows.push_back(i.model);
    }
  }
  return arrows;
}

TEST(DrawScene, WindColumnsDrawAnArrowBlowingAtTheAirframe) {
  // Wind from 0 to (0, 6, 0) m/s over 1 s, hovering at (1, 2, 1.5): at t = 0.5 s the arrow points along +y,
  // 0.12 m per m/s long (0.36 m), its tip 1.2 radii short of the airframe.
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "wind_x", "wind_y", "wind_z"});
  table.append({0.0, 1, 2, 1.5, 1, 0, 0, 0, 0, 0, 0});
  table.append({1.0, 1, 2, 1.5, 1, 0, 0, 0, 0, 6, 0});
  const TrajectorySampler traj(table, "windy");
  Fixture f;
  RenderSettings settings;
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  FrameBatches batches;
  scene.batches_at(0.0, {-3, -3, 2}, batches);
  EXPECT_TRUE(wind_arrows(batches).empty());  // still air: no arrow
  scene.batches_at(0.5, {-3, -3, 2}, batches);
  const auto arrows = wind_arrows(batches);
  ASSERT_EQ(arrows.size(), 1u);
  const Eigen::Vector3f axis = arrows[0].col(2).head<3>(), base = arrows[0].col(3).head<3>();
  EXPECT_TRUE(axis.isApprox(Eigen::Vector3f(0, 0.36f, 0), 1e-5f)) << axis.transpose();
  const float gap = static_cast<float>(1.2 * scene.airframe_model().radius_m);
  EXPECT_TRUE((base + axis).isApprox(Eigen::Vector3f(1, 2 - gap, 1.5f), 1e-5f)) << (base + axis).transpose();
  // A trajectory without wind columns draws none.
  const TrajectorySampler still(hover_table({1, 2, 1.5}, {0, 0, 0}, 4, 600.0), "hover");
  DrawScene(settings, demo_airframe("quad_x"), still, f.add()).batches_at(0.5, {-3, -3, 2}, batches);
  EXPECT_TRUE(wind_arrows(batches).empty());
}

TEST(DrawScene, RotorAngleIsTheIntegralOfTheSpeed) {
  const TrajectorySampler traj(hover_table({0, 0, 1}, {0, 0, 0}, 4, 50.0, 2.0), "hover");
  Fixture f;
  RenderSettings settings;
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  EXPECT_NEAR(scene.rotor_angle_rad(0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(scene.rotor_angle_rad(2, 1.3), 50.0 * 1.3, 1e-9);
  // 50 rad/s at 30 frames/s turns 1.67 rad per frame: too fast to show blades.
  EXPECT_NEAR(scene.rotation_per_frame_rad(0, 1.0), 50.0 / 30.0, 1e-9);
}

TEST(DrawScene, SlowRotorsShowBladesFastOnesTranslucentDiscs) {
  Fixture f;
  RenderSettings settings;
  FrameBatches batches;
  {
    // 6 rad/s at 30 fps: 0.2 rad per frame, below the strobing limit: blades (CW and CCW meshes).
    const TrajectorySampler slow(hover_table({0, 0, 1}, {0, 0, 0}, 6, 6.0), "slow");
    const DrawScene scene(settings, demo_airframe("hexa_x"), slow, f.add());
    scene.batches_at(0.5, {-3, -3, 2}, batches);
    EXPECT_EQ(count_instances(batches.opaque, int(PartMesh::kPropCw)), 3);
    EXPECT_EQ(count_instances(batches.opaque, int(PartMesh::kPropCcw)), 3);
    EXPECT_TRUE(batches.blended.empty());
  }
  f.meshes.clear();
  const TrajectorySampler fast(hover_table({0, 0, 1}, {0, 0, 0}, 6, 600.0), "fast");
  const DrawScene scene(settings, demo_airframe("hexa_x"), fast, f.add());
  scene.batches_at(0.5, {-3, -3, 2}, batches);
  EXPECT_EQ(count_instances(batches.blended, int(PartMesh::kPropDisc)), 6);
  EXPECT_LT(batches.blended[0].instances[0].color_rgba.w(), 1.0f);
  EXPECT_EQ(count_instances(batches.opaque, int(PartMesh::kArm)), 6);
  // Extreme slow motion (x0.001): 600 rad/s * 0.001 / 30 = 0.02 rad per output frame: the blades show again.
  settings.playback_speed = 0.001;
  f.meshes.clear();
  const DrawScene slow_motion(settings, demo_airframe("hexa_x"), fast, f.add());
  EXPECT_NEAR(slow_motion.rotation_per_frame_rad(0, 0.5), 600.0 * 0.001 / 30.0, 1e-9);
  slow_motion.batches_at(0.5, {-3, -3, 2}, batches);
  EXPECT_TRUE(batches.blended.empty());
}

// Settings with one part, "rig": the shipped example arm link, named relative to meshes/.
RenderSettings settings_with_rig(const std::string& joint_column = "") {
  RenderSettings settings;
  PartSettings rig;
  rig.name = "rig";
  rig.mesh_file = "examples/arm_link.obj";
  rig.joint_column = joint_column;
  settings.parts.push_back(rig);
  settings.scene_dir = ROTORLAB_SOURCE_DIR "/meshes";
  return settings;
}

// What a device reads ahead (GlDevice's mesh_files) is what the scene reads: none missed, none extra.
TEST(DrawScene, MeshFilesNamesEveryFileTheSceneReads) {
  Fixture f;
  RenderSettings settings = settings_with_rig();
  Obstacle mesh;
  mesh.shape = WorldShape::kMesh;
  mesh.mesh_file = ROTORLAB_SOURCE_DIR "/meshes/gear.obj";
  settings.world.push_back(mesh);
  std::vector<std::string> read;
  const TrajectorySampler traj(demo_flight_table({}), "flight");
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add(), [&read](const std::string& path) {
    read.push_back(path);
    return load_mesh(path);
  });
  std::vector<std::string> named = DrawScene::mesh_files(settings);
  std::sort(read.begin(), read.end());
  std::sort(named.begin(), named.end());
  named.erase(std::unique(named.begin(), named.end()), named.end());
  EXPECT_EQ(read, named);
  EXPECT_NE(std::find(named.begin(), named.end(), ROTORLAB_SOURCE_DIR "/meshes/examples/arm_link.obj"), named.end());
}

TEST(DrawScene, TrailGrowsWithTimeAndHidingTheAirframeLeavesOnlyParts) {
  Fixture f;
  RenderSettings settings = settings_with_rig("arm");
  settings.hide_default_airframe = true;
  DemoFlightOptions o;
  o.joint_column = "arm";
  const TrajectorySampler traj(demo_flight_table(o), "demo");
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  FrameBatches early, late;
  scene.batches_at(3.0, {-5, -5, 3}, early);
  scene.batches_at(9.0, {-5, -5, 3}, late);
  auto trail_indices = [](const FrameBatches& b) {
    int n = 0;
    for (const auto& batch : b.opaque) n = std::max(n, batch.index_count);
    return n;
  };
  EXPECT_GT(trail_indices(late), trail_indices(early));
  EXPECT_GT(trail_indices(early), 0);
  EXPECT_EQ(count_instances(early.opaque, int(PartMesh::kBody)), 0);
  EXPECT_TRUE(early.blended.empty());
  // The rig part follows its joint column: 0.8 sin(1.5 t) about y, so its x axis tilts by that angle.
  int rig_mesh = -1;
  for (size_t i = 0; i < f.meshes.size(); ++i) {
    if (f.meshes[i].bounds.max().x() > 0.39f && f.meshes[i].bounds.max().x() < 0.41f) rig_mesh = int(i);
  }
  ASSERT_GE(rig_mesh, 0);
  const PoseSample pose = traj.at(3.0);
  for (const auto& b : early.opaque) {
    if (b.mesh != rig_mesh) continue;
    const Eigen::Matrix3d body_from_rig = pose.attitude.toRotationMatrix().transpose() *
                                          b.instances[0].model.topLeftCorner<3, 3>().cast<double>();
    const double q = 0.8 * std::sin(1.5 * 3.0);
    EXPECT_NEAR(body_from_rig(2, 0), -std::sin(q), 1e-4);
  }
}

// The trail reads as a path beside the airframe, not a pole through it: every vertex of the trail's drawn
// triangles lies outside the airframe's reach (centre to propeller tip) at take-off (a vertical climb, the
// trail straight under the body), in the circle, and where a later lap passes over the take-off's column
// (t = 9.9 s: that old stretch is left out while the airframe is at it, the rest of the path drawn on both
// sides), and the tube is a line beside the airframe (radius under 3 % of the airframe's), not a broomstick.
TEST(DrawScene, TheTrailStopsShortOfTheAirframeAndIsThinBesideIt) {
  Fixture f;
  RenderSettings settings;
  const TrajectorySampler traj(demo_flight_table({}), "demo");
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  const double reach_m = scene.airframe_model().radius_m;
  ASSERT_NEAR(reach_m, 0.25 + 0.12, 1e-6);  // arm plus propeller
  EXPECT_LT(scene.trail_radius_m(), 0.03 * reach_m);
  ASSERT_GE(scene.trail_mesh(), 0);
  const MeshData& tube = f.meshes[size_t(scene.trail_mesh())];
  for (double t_s : {0.6, 1.0, 1.5, 3.0, 5.0, 9.9}) {
    FrameBatches batches;
    scene.batches_at(t_s, {-5, -5, 3}, batches);
    const Eigen::Vector3f at = batches.airframe_position_m.cast<float>();
    int drawn = 0, runs = 0;
    for (const Batch& b : batches.opaque) {
      if (b.mesh != scene.trail_mesh()) continue;
      ++runs;
      for (int i = b.first_index; i < b.index_count; ++i) {
        const uint32_t v = tube.indices[size_t(i)];
        const Eigen::Vector3f p(tube.vertices[6 * v], tube.vertices[6 * v + 1], tube.vertices[6 * v + 2]);
        ASSERT_GT((p - at).norm(), reach_m) << "t = " << t_s << " s: trail vertex " << p.transpose();
        ++drawn;
      }
    }
    if (t_s > 0.9) {
      EXPECT_GT(drawn, 0) << "t = " << t_s << " s: the trail behind the airframe is drawn";
    }
    if (t_s == 9.9) {
      EXPECT_EQ(runs, 2) << "the climb's column left out where the lap crosses it: the path before and after";
    }
  }
}

TEST(DrawScene, JointColumnMissingFromTheTrajectoryIsAnInputError) {
  Fixture f;
  RenderSettings settings;
  PartSettings rig;
  rig.name = "rig";
  rig.mesh_file = part_mesh_path("box.obj");
  rig.joint_column = "elbow";
  settings.parts.push_back(rig);
  const TrajectorySampler traj(hover_table({0, 0, 1}, {0, 0, 0}, 4, 600.0), "hover");
  try {
    DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow'"), std::string::npos) << e.what();
  }
}

// Where the instances of the colour `rgb` are (their frames' origins).
std::vector<Eigen::Vector3f> instances_coloured(const FrameBatches& batches, const Eigen::Vector3f& rgb) {
  std::vector<Eigen::Vector3f> at;
  for (const auto& b : batches.opaque) {
    for (const auto& i : b.instances) {
      if ((i.color_rgba.head<3>() - rgb).norm() < 1e-6f) at.push_back(i.model.col(3).head<3>());
    }
  }
  return at;
}

// A part with an attach column (the arm's payload): on its parent from the first row where the column is 1;
// before, waiting at its world position of that row, moved back along its support's velocity; a column
// that never reaches 1 draws no part.
TEST(DrawScene, AnAttachedPartWaitsWhereItIsPickedUp) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "payload_attached"});
  for (int k = 0; k <= 4; ++k) table.append({0.5 * k, 0.5 * k, 0, 1, 1, 0, 0, 0, k >= 2 ? 1.0 : 0.0});
  const TrajectorySampler traj(table, "pickup");
  Fixture f;
  RenderSettings settings;
  PartSettings load;
  load.name = "load";
  load.mesh_file = part_mesh_path("box.obj");
  load.position_m = Eigen::Vector3d(0, 0, -0.3);
  load.color_rgb = Eigen::Vector3d(0.1, 0.9, 0.3);
  load.attach_column = "payload_attached";
  load.detached_velocity_m_s = Eigen::Vector3d(0, 0.2, 0);
  settings.parts.push_back(load);
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  const Eigen::Vector3f green(0.1f, 0.9f, 0.3f);
  FrameBatches batches;
  scene.batches_at(0.5, {-3, -3, 2}, batches);  // picked up at t = 1 s at (1, 0, 0.7); 0.5 s before, 0.1 m back
  auto at = instances_coloured(batches, green);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_TRUE(at[0].isApprox(Eigen::Vector3f(1.0f, -0.1f, 0.7f), 1e-5f)) << at[0].transpose();
  scene.batches_at(1.5, {-3, -3, 2}, batches);  // riding on the body
  at = instances_coloured(batches, green);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_TRUE(at[0].isApprox(Eigen::Vector3f(1.5f, 0.0f, 0.7f), 1e-5f)) << at[0].transpose();
  TrajectoryTable never(table.columns());
  for (int k = 0; k <= 4; ++k) never.append({0.5 * k, 0.5 * k, 0, 1, 1, 0, 0, 0, 0.0});
  const TrajectorySampler missed(never, "missed");
  DrawScene(settings, demo_airframe("quad_x"), missed, f.add()).batches_at(1.5, {-3, -3, 2}, batches);
  EXPECT_TRUE(instances_coloured(batches, green).empty());
}

TEST(DrawScene, SceneInARelativeFolderFindsItsOwnMeshes) {
  // `rotorlab render tests/data/render_scenes/scene.yaml` from the source folder (the tests' cwd): the
  // scene folder is relative, and its meshes must be looked up there once, not under that folder twice.
  const std::string dir = "tests/data/render_scenes";
  const YamlSection root(YAML::Load("render:\n  world:\n    - {mesh: cube.obj}\n"
                                    "  parts:\n    - {name: base, mesh: cube.obj}\n"),
                         dir + "/scene.yaml", "");
  RenderSettings settings = parse_render_settings(root.child("render"), dir);
  settings.world = read_world(root, dir).obstacles;  // the scene layer reads the world, as a scene load does
  const TrajectorySampler traj(hover_table({0, 0, 1}, {0, 0, 0}, 4, 600.0), "hover");
  Fixture f;
  const DrawScene scene(settings, demo_airframe("quad_x"), traj, f.add());
  // The scene's cube (8 corners, 6 quads = 12 triangles) is one mesh, read once although the world
  // object and the part both name it.
  const MeshData cube = load_mesh(dir + "/cube.obj");
  ASSERT_EQ(cube.vertex_count(), 8u);
  ASSERT_EQ(cube.indices.size(), 36u);
  std::vector<int> cube_ids;
  for (size_t i = 0; i < f.meshes.size(); ++i) {
    if (f.meshes[i].vertices == cube.vertices && f.meshes[i].indices == cube.indices) cube_ids.push_back(int(i));
  }
  ASSERT_EQ(cube_ids.size(), 1u);
  // Drawn twice: the world object at the origin, the part on the body hovering at z = 1 m.
  FrameBatches batches;
  scene.batches_at(0.5, {-3, -3, 2}, batches);
  std::vector<float> heights_m;
  for (const auto& b : batches.opaque) {
    if (b.mesh != cube_ids[0]) continue;
    for (const auto& i : b.instances) heights_m.push_back(i.model(2, 3));
  }
  std::sort(heights_m.begin(), heights_m.end());
  ASSERT_EQ(heights_m.size(), 2u);
  EXPECT_NEAR(heights_m[0], 0.0f, 1e-6f);
  EXPECT_NEAR(heights_m[1], 1.0f, 1e-6f);
}

}  // namespace
}  // namespace rotorlab
