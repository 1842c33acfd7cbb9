#include "sim/control/geometric_controller.h"
#include "sim/loader/controller_readers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "sim/dynamics/rigid_body.h"
#include "sim/run/simulator.h"
#include "tests/support/closed_loop.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }

TEST(Geometric, AttitudeErrorIsSineOfTheAngle) {
  // R_d = I, R = rotation by a about x: 1/2 (R - R^T)^v = sin(a) x (Lee et al., eq. 10 for this case).
  for (const double a : {0.1, 1.0, 170.0 * M_PI / 180.0}) {
    EXPECT_TRUE(attitude_error(Eigen::Matrix3d::Identity(), rot_x(a)).isApprox(std::sin(a) * Eigen::Vector3d::UnitX(), 1e-12));
  }
}

TEST(Geometric, DesiredRotationHeadsAlongYaw) {
  const Eigen::Matrix3d r = geometric_desired_rotation(Eigen::Vector3d(0, 0, 5), M_PI / 2);
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(Geometric, HoverCommandIsHoverSpeed) {
  const Airframe a = test::hummingbird("octo_x");
  GeometricController c(a, GeometricConfig{});
  State s;
  s.position_m = Eigen::Vector3d(0, 0, 2);
  ReferenceSample ref;
  ref.position_m = s.position_m;
  const ControlOutput out = c.update(s, ref, 0.001);
  EXPECT_NEAR(out.thrust_N, 0.5 * 9.81, 1e-9);
  for (Eigen::Index i = 0; i < 8; ++i) EXPECT_NEAR(out.rotor_speed_cmd_rad_s[i], std::sqrt(0.5 * 9.81 / (8 * 5.57e-6)), 1e-6);
  EXPECT_EQ(out.logged.size(), 6);
}

}  // namespace
}  // namespace rotorlab
