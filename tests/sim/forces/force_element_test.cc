#include "sim/forces/force_element.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/input_error.h"
#include "sim/dynamics/multirotor_plant.h"
#include "sim/forces/rotor_forces.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

PlantVector state_with(const Model& m, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                       const Eigen::VectorXd& speeds) {
  PlantVector x = PlantVector::Zero(m.layout().size());
  StateLayout::position(x) = p;
  StateLayout::set_quaternion(x, q);
  m.layout().rotor_speeds(x) = speeds;
  return x;
}

TEST(RotorForces, FreeAirIsTheMixerWrench) {
  const Model m(test::hummingbird("hexa_x"));
  Eigen::VectorXd w(6);
  w << 400, 420, 440, 460, 480, 500;
  const PlantVector x = state_with(m, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), w);
  ForceAccumulator acc;
  accumulate_forces({std::make_shared<RotorForces>()}, ForceInput{m, 0.0, x}, acc);
  const Wrench expected = Mixer(m.rotors()).wrench(w);
  EXPECT_EQ(acc.force_body_N, expected.head<3>());  // bit for bit: the scenes' CSVs must not move
  EXPECT_EQ(acc.torque_body_N_m, expected.tail<3>());
  EXPECT_EQ(acc.force_world_N, Eigen::Vector3d::Zero());
}

TEST(ForceElements, EachElementReadsItsOwnDiscreteState) {
  // Two pushes, each adding its own state's value as an upward world force: 2 N + 5 N.
  struct PushFromState : ForceElement {
    const char* name() const override { return "push"; }
    Eigen::Index discrete_state_size() const override { return 1; }
    void add_forces(const ForceInput& in, ForceAccumulator& acc) const override { acc.force_world_N.z() += (*in.state)[0]; }
  };
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state_with(m, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), Eigen::Vector4d::Zero());
  const ForceElementList elements{std::make_shared<RotorForces>(), std::make_shared<PushFromState>(),
                                  std::make_shared<PushFromState>()};
  ElementStates states = initial_element_states(elements, ForceInput{m, 0.0, x});
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].size(), 0);
  states[1][0] = 2.0;
  states[2][0] = 5.0;
  ForceAccumulator acc;
  accumulate_forces(elements, ForceInput{m, 0.0, x}, states, acc);
  EXPECT_EQ(acc.force_world_N.z(), 7.0);
}

TEST(RotorForces, ThrustScaleActsOnItsRotorOnly) {
  // An element that halves rotor 1 (ground effect would raise it): rotor 1's column of H counts half.
  struct HalveRotor1 : ForceElement {
    const char* name() const override { return "halve"; }
    void scale_rotors(const ForceInput&, ForceAccumulator& acc) const override { acc.thrust_scale[0] *= 0.5; }
    void add_forces(const ForceInput&, ForceAccumulator&) const override {}
  };
  const Model m(test::hummingbird("quad_x"));
  const Eigen::Vector4d w(500, 500, 500, 500);
  const PlantVector x = state_with(m, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), w);
  ForceAccumulator acc;
  // Listed after the rotors on purpose: scale_rotors runs for every element before any add_forces.
  accumulate_forces({std::make_shared<RotorForces>(), std::make_shared<HalveRotor1>()}, ForceInput{m, 0.0, x}, acc);
  const double ct = m.rotors()[0].thrust_factor_N_s2;
  EXPECT_NEAR(acc.force_body_N.z(), 3.5 * ct * 500 * 500, 1e-12);
  // Equal speeds balance every torque; halving rotor 1 (at r1, thrust F1 up) leaves minus half of its
  // moment r1 x F1 = (y F1, -x F1, 0).
  const Eigen::Vector3d r1 = m.rotors()[0].position_m;
  const double f1 = ct * 500 * 500;
  EXPECT_NEAR(acc.torque_body_N_m.x(), -0.5 * r1.y() * f1, 1e-12);
  EXPECT_NEAR(acc.torque_body_N_m.y(), 0.5 * r1.x() * f1, 1e-12);
}

TEST(ForceAccumulator, WorldForceAtAPointAddsItsMomentInBodyFrame) {
  // Body yawed 90 deg at (1, 2, 3); a push of 2 N along world +x at 0.5 m above the CoG. Moment about the
  // CoG in world: r x F = (0, 0, 0.5) x (2, 0, 0) = (0, 1, 0); in the body frame (yaw 90 deg): (1, 0, 0).
  const Model m(test::hummingbird("quad_x"));
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const PlantVector x = state_with(m, Eigen::Vector3d(1, 2, 3), yaw90, Eigen::VectorXd::Zero(4));
  ForceAccumulator acc;
  acc.reset(4);
  acc.add_world_force_at(ForceInput{m, 0.0, x}, Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1, 2, 3.5));
  EXPECT_TRUE(acc.force_world_N.isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_NEAR((acc.torque_body_N_m - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(Model, TooManyRotorsIsRefusedBeforeAnythingIsSizedByThem) {
  Airframe a = test::hummingbird("quad_x");
  a.rotors.resize(40, a.rotors[0]);
  EXPECT_THROW(Model{a}, InputError);
  EXPECT_THROW(MultirotorPlant(a, World{}, {}), InputError);  // MotorBank's fixed buffers are never touched
}

}  // namespace
}  // namespace rotorlab
