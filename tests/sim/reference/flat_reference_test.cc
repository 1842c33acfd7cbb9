#include "sim/reference/flat_reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/closed_loop.h"

namespace rotorlab {
namespace {

// The flatness feed-forward against central differences of the attitude itself along a circle with yaw.
TEST(FlatReference, RatesAreTheDerivativesOfTheAttitude) {
  for (const Heading heading : {Heading::kLee, Heading::kZyx}) {
  const auto at = [heading](double t) {
    ReferenceSample ref = test::circle(t, 1.5, 1.7, 2.0);
    ref.yaw_rad = 0.3 * t + 0.1 * t * t;
    ref.yaw_rate_rad_s = 0.3 + 0.2 * t;
    ref.yaw_acceleration_rad_s2 = 0.2;
    return reference_attitude(ref, 9.81, heading);
  };
  const double t = 0.8, h = 1e-5;
  const FlatAttitude f = at(t);
  const Eigen::Matrix3d dr = (at(t + h).rotation - at(t - h).rotation) / (2 * h);
  const Eigen::Matrix3d w_hat = f.rotation.transpose() * dr;
  EXPECT_TRUE(Eigen::Vector3d(w_hat(2, 1), w_hat(0, 2), w_hat(1, 0)).isApprox(f.body_rates_rad_s, 1e-7));
  const Eigen::Vector3d dw = (at(t + h).body_rates_rad_s - at(t - h).body_rates_rad_s) / (2 * h);
  EXPECT_TRUE(dw.isApprox(f.body_accel_rad_s2, 1e-6)) << dw.transpose() << " vs " << f.body_accel_rad_s2.transpose();
  if (heading == Heading::kZyx) {  // the ZYX yaw is the reference's
    EXPECT_NEAR(std::atan2(f.rotation(1, 0), f.rotation(0, 0)), 0.3 * t + 0.1 * t * t, 1e-12);
  }
  }
  // Hover with a yaw rate: the body turns about its own z only.
  ReferenceSample hover;
  hover.yaw_rate_rad_s = 0.7;
  EXPECT_TRUE(reference_attitude(hover, 9.81).body_rates_rad_s.isApprox(Eigen::Vector3d(0, 0, 0.7), 1e-12));
}

}  // namespace
}  // namespace rotorlab
