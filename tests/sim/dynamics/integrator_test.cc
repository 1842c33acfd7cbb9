#include "sim/dynamics/integrator.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

namespace rotorlab {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;

double decay_error(IntegratorKind kind, double h) {
  // x' = -x, x(0) = 1, integrate to t = 1: exact e^-1.
  V1 x = V1::Constant(1.0);
  const auto f = [](double, const V1& xs, V1& d) { d = -xs; };
  const int steps = static_cast<int>(std::lround(1.0 / h));
  for (int k = 0; k < steps; ++k) integrate_step(kind, f, k * h, h, x);
  return std::abs(x[0] - std::exp(-1.0));
}

TEST(Integrator, Rk4IsFourthOrder) {
  const double ratio = decay_error(IntegratorKind::kRk4, 0.1) / decay_error(IntegratorKind::kRk4, 0.05);
  EXPECT_NEAR(ratio, 16.0, 1.0);
  EXPECT_LT(decay_error(IntegratorKind::kRk4, 0.01), 1e-10);
}

TEST(Integrator, EulerIsFirstOrder) {
  const double ratio = decay_error(IntegratorKind::kEuler, 0.01) / decay_error(IntegratorKind::kEuler, 0.005);
  EXPECT_NEAR(ratio, 2.0, 0.05);
  // One Euler step of size h multiplies by (1 - h): 0.9^10 after 10 steps.
  EXPECT_NEAR(decay_error(IntegratorKind::kEuler, 0.1), std::exp(-1.0) - std::pow(0.9, 10), 1e-14);
}

TEST(Integrator, TimeDependentInput) {
  // x' = t: x(2) = 2 exactly for RK4 (polynomial of degree <= 4).
  V1 x = V1::Zero();
  const auto f = [](double t, const V1&, V1& d) { d[0] = t; };
  for (int k = 0; k < 4; ++k) rk4_step(f, k * 0.5, 0.5, x);
  EXPECT_NEAR(x[0], 2.0, 1e-14);
}

TEST(Integrator, Names) {
  EXPECT_EQ(integrator_name(IntegratorKind::kRk4), "rk4");
  EXPECT_EQ(integrator_name(IntegratorKind::kEuler), "euler");
}

}  // namespace
}  // namespace rotorlab
