#include "sim/model/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rotorlab {
namespace {

TEST(Obstacle, SignedDistanceOfABoxFromItsFacesEdgesAndInside) {
  Obstacle box;
  box.position_m = {1, 2, 3};
  box.size_m = {2, 4, 6};  // half extents 1, 2, 3
  EXPECT_NEAR(box.signed_distance_m({1 + 1 + 0.5, 2, 3}), 0.5, 1e-12);       // off the +x face
  EXPECT_NEAR(box.signed_distance_m({1 + 1 + 3, 2 + 2 + 4, 3}), 5.0, 1e-12);  // off an edge: 3-4-5
  EXPECT_NEAR(box.signed_distance_m({1, 2, 3}), -1.0, 1e-12);                 // centre: depth to the nearest face
  EXPECT_NEAR(box.signed_distance_m({1, 2 + 2, 3}), 0.0, 1e-12);              // on a face
}

TEST(Obstacle, ARotatedBoxMeasuresAlongItsOwnAxes) {
  // A thin wall 0.1 m thick along its x, turned 90 deg about z: it is now thin along world y.
  Obstacle wall;
  wall.size_m = {0.1, 4, 2};
  wall.roll_pitch_yaw_rad = {0, 0, M_PI / 2};
  EXPECT_NEAR(wall.signed_distance_m({0, 1.05, 0}), 1.0, 1e-12);
  EXPECT_NEAR(wall.signed_distance_m({1.5, 0, 0}), -0.05, 1e-12);  // inside: 0.05 m deep, to the nearer thin face
}

TEST(Obstacle, MeshesHaveNoCollisionShape) {
  Obstacle mesh;
  mesh.shape = WorldShape::kMesh;
  EXPECT_EQ(mesh.signed_distance_m({0, 0, 0}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace rotorlab
