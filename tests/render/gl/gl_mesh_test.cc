// Mesh loading (assimp) and the trail tube geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "render/mesh/mesh.h"

namespace rotorlab {
namespace {

TEST(LoadMesh, UnitCubeHasTwelveTrianglesAndItsCorners) {
  const MeshData box = load_mesh(part_mesh_path("box.obj"));
  EXPECT_EQ(box.indices.size(), 36u);
  EXPECT_LT((box.bounds.min() - Eigen::Vector3f::Constant(-0.5f)).norm(), 1e-6f);
  EXPECT_LT((box.bounds.max() - Eigen::Vector3f::Constant(0.5f)).norm(), 1e-6f);
  // Every face normal is a unit axis vector pointing outwards: n . p = 0.5 for each vertex on the face.
  for (size_t v = 0; v < box.vertex_count(); ++v) {
    const Eigen::Map<const Eigen::Vector3f> p(&box.vertices[6 * v]), n(&box.vertices[6 * v + 3]);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
    EXPECT_NEAR(n.dot(p), 0.5f, 1e-5f);
  }
}

TEST(LoadMesh, EveryPartMeshLoadsInMetres) {
  for (const char* name : {"body.obj", "arm.obj", "motor.obj", "prop_cw.obj", "prop_ccw.obj", "prop_disc.obj",
                           "gear.obj", "sphere.obj", "arrow.obj", "examples/arm_link.obj", "examples/brush.obj",
                           "examples/roller.obj", "examples/foam.obj", "examples/tank.obj"}) {
    const MeshData m = load_mesh(part_mesh_path(name));
    EXPECT_GT(m.indices.size(), 0u) << name;
    EXPECT_LT(m.bounds.diagonal().norm(), 1.8f) << name;  // metres, not millimetres
  }
  // The propellers have the documented 0.12 m radius.
  const MeshData prop = load_mesh(part_mesh_path("prop_ccw.obj"));
  EXPECT_NEAR(prop.bounds.max().x(), 0.12f, 0.002f);
  EXPECT_NEAR(load_mesh(part_mesh_path("arm.obj")).bounds.max().x(), 1.0f, 1e-5f);
}

TEST(LoadMesh, MissingAndBrokenFilesNameTheFile) {
  try {
    load_mesh("/nonexistent/rig.stl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.stl"), std::string::npos);
  }
  const auto broken = std::filesystem::temp_directory_path() / "rotorlab_broken_mesh.obj";
  std::ofstream(broken) << "this is not a mesh\n";
  EXPECT_THROW(load_mesh(broken.string()), InputError);
  std::filesystem::remove(broken);
}

TEST(MakeTube, RingsOfRadiusAroundEachPointAndSixIndicesPerSideAndSegment) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const MeshData tube = make_tube(points, 0.05f, kTubeSides);
  EXPECT_EQ(tube.vertex_count(), 3u * kTubeSides);
  EXPECT_EQ(tube.indices.size(), 2u * 6u * kTubeSides);
  for (size_t v = 0; v < kTubeSides; ++v) {  // first ring: in the plane x = 0, 5 cm from the axis
    const Eigen::Map<const Eigen::Vector3f> p(&tube.vertices[6 * v]);
    EXPECT_NEAR(p.x(), 0.0f, 1e-6f);
    EXPECT_NEAR(p.norm(), 0.05f, 1e-6f);
  }
}

TEST(MakeTube, CoincidentPointsGiveFiniteRingsAroundThem) {
  // A hover's path (one point, repeated) and a path that starts with a pause: every vertex finite, every
  // ring the radius from its point (a NaN vertex made the whole view's shadow box NaN).
  for (const std::vector<Eigen::Vector3f>& points :
       {std::vector<Eigen::Vector3f>{{1, 2, 3}, {1, 2, 3}}, std::vector<Eigen::Vector3f>{{0, 0, 1}, {0, 0, 1}, {0, 1, 1}}}) {
    const MeshData tube = make_tube(points, 0.05f, kTubeSides);
    ASSERT_EQ(tube.vertex_count(), points.size() * kTubeSides);
    EXPECT_TRUE(tube.bounds.min().allFinite() && tube.bounds.max().allFinite());
    for (size_t v = 0; v < tube.vertex_count(); ++v) {
      const Eigen::Map<const Eigen::Vector3f> p(&tube.vertices[6 * v]), n(&tube.vertices[6 * v + 3]);
      EXPECT_NEAR((p - points[v / kTubeSides]).norm(), 0.05f, 1e-6f) << "vertex " << v;
      EXPECT_NEAR(n.norm(), 1.0f, 1e-5f) << "vertex " << v;
    }
  }
}

TEST(DecimatePath, KeepsPointsAtLeastTheSpacingApartAndTheLast) {
  std::vector<Eigen::Vector3d> path;
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i) {
    path.emplace_back(0.01 * i, 0, 0);  // 1 cm steps over 1 m
    t.push_back(0.1 * i);
  }
  std::vector<Eigen::Vector3f> kept;
  std::vector<double> kept_t;
  decimate_path(path, t, 0.095, kept, kept_t);
  ASSERT_EQ(kept.size(), 11u);  // 0, 0.1, ..., 1.0: the first points at least 9.5 cm on, the last always
  EXPECT_NEAR(kept_t.back(), 10.0, 1e-12);
  EXPECT_NEAR(kept[1].x(), 0.10f, 1e-6f);
}

// With a tolerance, a straight stretch is kept in chords as long as allowed, and a curve in chords that pass
// within the tolerance of every point they skip (checked here point by point, against the circle itself).
TEST(DecimatePath, StraightStretchesInLongChordsCurvesWithinTheTolerance) {
  std::vector<Eigen::Vector3d> path;
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i) {  // 1 cm steps along x over 1 m, then a quarter circle of radius 0.2 m
    path.emplace_back(0.01 * i, 0, 0);
    t.push_back(0.01 * i);
  }
  const double radius_m = 0.2, pi = 3.14159265358979323846;
  for (int i = 1; i <= 200; ++i) {
    const double a = 0.5 * pi * i / 200.0;
    path.emplace_back(1.0 + radius_m * std::sin(a), radius_m * (1.0 - std::cos(a)), 0);
    t.push_back(1.0 + 0.01 * i);
  }
  const double min_m = 0.02, max_m = 0.12, tolerance_m = 0.001;
  std::vector<Eigen::Vector3f> kept;
  std::vector<double> kept_t;
  decimate_path(path, t, min_m, kept, kept_t, max_m, tolerance_m);
  // The straight metre: chords of 12 cm (the longest allowed), 9 of them before the curve begins.
  ASSERT_GE(kept.size(), 10u);
  for (size_t k = 1; k < 9; ++k) EXPECT_NEAR(kept[k].x() - kept[k - 1].x(), 0.12f, 1e-5f) << k;
  // On the curve a chord of length c lies c^2 / (8 R) from the arc at most: 1 mm allows c = 4 cm.
  size_t j = 0;
  for (size_t k = 1; k < kept.size(); ++k) {
    const Eigen::Vector3d a = kept[k - 1].cast<double>(), b = kept[k].cast<double>();
    EXPECT_LE((b - a).norm(), max_m + 1e-6);
    for (; j < path.size() && t[j] < kept_t[k]; ++j) {
      const double f = std::clamp((path[j] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      EXPECT_LE((path[j] - (a + f * (b - a))).norm(), tolerance_m + 1e-6) << "point " << j;
    }
  }
  const double longest_arc_chord_m = std::sqrt(8.0 * radius_m * tolerance_m);
  EXPECT_LE(kept.size(), 9u + size_t(std::ceil(0.5 * pi * radius_m / (0.9 * longest_arc_chord_m))) + 2u);
  EXPECT_EQ(kept_t.back(), t.back());
}

}  // namespace
}  // namespace rotorlab
