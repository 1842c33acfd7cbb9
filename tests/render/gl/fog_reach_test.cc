// Where the fog is zero: the ground rows seen nearer than the fog's start, against each pixel's view depth
// found from the camera's own frame (a ray through the pixel centre met with the ground plane), not from
// the view-projection matrix the function inverts.
#include "render/gl/fog_reach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/view/camera.h"

namespace rotorlab {
namespace {

constexpr int kWidth = 320, kHeight = 180;
constexpr float kGroundZ = 0.25f;

// As FrameRenderer draws: the picture upside down (GL row 0 is the picture's top).
Eigen::Matrix4f view_proj(const CameraPose& camera) {
  const Eigen::Matrix4f flip = Eigen::Vector4f(1, -1, 1, 1).asDiagonal();
  return flip * projection_matrix(camera, double(kWidth) / kHeight, 0.05, 3000.0) * view_matrix(camera);
}

// View depth of the ground at the centre of pixel (column, GL row); infinity where the ray misses it.
double ground_depth(const CameraPose& camera, int column, int row) {
  const Eigen::Vector3d f = (camera.target_m - camera.eye_m).normalized();
  const Eigen::Vector3d r = f.cross(camera.up).normalized(), u = r.cross(f);
  const double tan_half = std::tan(0.5 * camera.fov_deg * M_PI / 180.0);
  const double across = (2.0 * (column + 0.5) / kWidth - 1.0) * tan_half * kWidth / kHeight;
  const double up = (1.0 - 2.0 * (row + 0.5) / kHeight) * tan_half;
  const Eigen::Vector3d ray = f + across * r + up * u;  // one metre of view depth per unit
  const double t = (kGroundZ - camera.eye_m.z()) / ray.z();
  return t > 0.0 ? t : INFINITY;
}

double row_farthest(const CameraPose& camera, int row) {
  double far = 0.0;
  for (int c = 0; c < kWidth; ++c) far = std::max(far, ground_depth(camera, c, row));
  return far;
}

// Every pixel of the rows found sees the ground nearer than the fog's start, and every row whose pixels
// all see it nearer than 99 % of that is found, but for a row's margin at each end of their run.
void expect_rows_exact(const CameraPose& camera, float fog_start_m) {
  const PixelRect rows = rows_before_fog(view_proj(camera), kGroundZ, fog_start_m, kWidth, kHeight);
  const auto near = [&](int row) { return row >= 0 && row < kHeight && row_farthest(camera, row) < 0.99 * fog_start_m; };
  int inside = 0;
  for (int row = 0; row < kHeight; ++row) {
    const bool found = rows.width == kWidth && row >= rows.y && row < rows.y + rows.height;
    if (found) {
      EXPECT_LT(row_farthest(camera, row), fog_start_m) << "row " << row;
      ++inside;
    } else {
      EXPECT_FALSE(near(row - 1) && near(row) && near(row + 1)) << "row " << row << " left out";
    }
  }
  EXPECT_GT(inside, 0);
}

TEST(RowsBeforeFog, AFollowCameraLooksDownOnGroundNearerThanTheFogUpToRowsUnderTheHorizon) {
  CameraPose camera;
  camera.eye_m = {-2.5, 0.3, 3.0};
  camera.target_m = {0.0, 0.0, 2.0};
  expect_rows_exact(camera, 30.0f);
  expect_rows_exact(camera, 8.0f);  // the fog's start on the frame: fewer rows
}

TEST(RowsBeforeFog, ARolledCameraKeepsOnlyRowsNearerThanTheFogAtBothEnds) {
  CameraPose camera;
  camera.eye_m = {-6.0, -4.0, 2.0};
  camera.target_m = {0.0, 0.0, 0.5};
  for (double roll : {-0.4, 0.4}) {  // the far end of a row on either side
    camera.up = Eigen::Vector3d(0.3, roll, 1.0).normalized();
    expect_rows_exact(camera, 12.0f);
  }
}

TEST(RowsBeforeFog, NoneWhenTheCameraLooksAtTheSkyAllWhenOrthographic) {
  CameraPose sky;
  sky.eye_m = {0.0, 0.0, 2.0};
  sky.target_m = {10.0, 0.0, 12.0};
  const PixelRect none = rows_before_fog(view_proj(sky), kGroundZ, 30.0f, kWidth, kHeight);
  EXPECT_TRUE(none.width == 0 || none.height == 0);
  CameraPose top;
  top.eye_m = {0.0, 0.0, 20.0};
  top.target_m = {0.0, 0.0, 0.0};
  top.up = Eigen::Vector3d::UnitX();
  top.orthographic = true;
  const PixelRect all = rows_before_fog(view_proj(top), kGroundZ, 30.0f, kWidth, kHeight);
  EXPECT_EQ(all.y, 1);  // a row's margin each side
  EXPECT_EQ(all.height, kHeight - 2);
}

TEST(AllBeforeFog, EveryCornerNearerThanTheFogsStart) {
  const std::vector<Eigen::Vector3f> corners = {{1, 0, 0}, {0, 29.9f, 0}, {-3, 4, 0}};
  EXPECT_TRUE(all_before_fog(corners, Eigen::Vector3f::Zero(), 30.0f));
  EXPECT_FALSE(all_before_fog(corners, Eigen::Vector3f::Zero(), 29.9f));
}

}  // namespace
}  // namespace rotorlab
