#include "sim/loader/scene_planar.h"
#include "sim/run/planar_simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

Scene planar_scene(const std::string& planar_yaml, std::vector<Waypoint> wps, double duration_s) {
  Scene s = test::waypoint_scene("quad_x", std::move(wps), duration_s);
  s.model = ModelKind::kPlanar;
  s.simulation.log_period_s = 0.001;
  s.planar = read_planar(test::yaml_section(planar_yaml, "planar"), s.airframe);
  return s;
}

// Time from t0 until column first reaches 63.2 % of the step from `from` to `to`.
double time_to_63(const TrajectoryTable& t, const std::string& column, double t0, double from, double to) {
  const auto& time = t.column("t");
  const auto& v = t.column(column);
  for (size_t i = 0; i < t.rows(); ++i) {
    if (time[i] >= t0 && (v[i] - from) / (to - from) >= 1.0 - std::exp(-1.0)) return time[i] - t0;
  }
  return INFINITY;
}

TEST(Planar, ExerciseAOpenLoopMatchesEquation10) {
  // Constant T and tau from rest at height 5: theta = tau t^2 / (2 I), and with T = m g and theta
  // small the height barely changes; check theta and x against the closed forms.
  const double tau = 1e-4, iyy = 3.68e-3, m = 0.5, g = 9.81;
  const Scene s = planar_scene("{mode: open_loop, inputs: [{t: 0, thrust: 4.905, torque: 0.0001}]}",
                               {waypoint(0, 0, 0, 0)}, 1.0);
  const SimulationResult r = simulate(s);
  const TrajectoryTable& t = r.trajectory;
  const size_t last = t.rows() - 1;
  EXPECT_NEAR(t.column("theta")[last], tau / (2 * iyy), 1e-9);
  EXPECT_NEAR(t.column("pitch")[last], tau / (2 * iyy), 1e-9);
  // x'' = g sin(a t^2) ~ g a t^2 with a = tau/(2I): x(1) ~ g a / 12 (a t^2 small: 0.0136).
  const double a = tau / (2 * iyy);
  EXPECT_NEAR(t.column("x")[last], g * a / 12.0, 2e-6);
  // z (down) grows as the thrust tilts: z'' = g (1 - cos(a t^2)) ~ g a^2 t^4 / 2 -> z(1) ~ g a^2 / 60.
  EXPECT_NEAR(t.column("z_p")[last], g * a * a / 60.0, 1e-7);
  EXPECT_NEAR(t.column("z")[last], -t.column("z_p")[last], 1e-15);
  EXPECT_EQ(t.column("T")[last], m * g);
}

TEST(Planar, ExerciseBPitchTimeConstantIs0p2s) {
  const Scene s = planar_scene("{mode: pitch, pitch_reference: [{t: 0.5, theta_deg: 10}]}",
                               {waypoint(0, 0, 0, 0)}, 2.0);
  const SimulationResult r = simulate(s);
  const double tc = time_to_63(r.trajectory, "theta", 0.5, 0.0, 10.0 * M_PI / 180.0);
  EXPECT_NEAR(tc, 0.2, 0.15 * 0.2);
  // T = m g / cos(theta) holds the height.
  EXPECT_NEAR(r.trajectory.column("z").back(), 0.0, 1e-3);  // T is held between 1 ms ticks
  // Analytic: theta'' = Kq (Ktheta e - theta'), poles of s^2 + Kq s + Kq Ktheta.
  const PlanarGains g;
  const double kq = g.pitch_rate.kp.x(), kt = g.pitch.kp.x();
  const double disc = std::sqrt(kq * kq / 4 - kq * kt);
  const double p1 = kq / 2 - disc, p2 = kq / 2 + disc;
  const double y = 1 - (p2 * std::exp(-p1 * tc) - p1 * std::exp(-p2 * tc)) / (p2 - p1);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 0.01);
}

TEST(Planar, RampPitchReferenceIsTrackedWithTheLoopLag) {
  // Ramp 0 -> 0.2 rad over 1 s. For a ramp of slope a the type-1 loop of s^2 + Kq s + Kq Kt lags by
  // a / Kt (steady-state ramp error), here 0.2 / 5.1 = 0.039 rad.
  const Scene s = planar_scene(
      "{mode: pitch, pitch_interpolation: linear, pitch_reference: [{t: 0, theta: 0}, {t: 1, theta: 0.2}]}",
      {waypoint(0, 0, 0, 0)}, 1.5);
  const TrajectoryTable t = simulate(s).trajectory;
  EXPECT_NEAR(t.column("theta_ref")[900], 0.18, 1e-9);
  EXPECT_NEAR(t.column("theta_ref")[900] - t.column("theta")[900], 0.2 / PlanarGains().pitch.kp.x(), 1e-3);
  EXPECT_NEAR(t.column("theta_ref")[1400], 0.2, 1e-12);
}

TEST(Planar, ExerciseCPositionTimeConstantIs1p5s) {
  const Scene s = planar_scene("{mode: position}", {waypoint(0, 0, 0, 0), waypoint(1, 1, 0, 0)}, 10.0);
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged);
  const double tc = time_to_63(r.trajectory, "x", 1.0, 0.0, 1.0);
  EXPECT_NEAR(tc, 1.5, 0.15 * 1.5);
  EXPECT_NEAR(r.trajectory.column("x").back(), 1.0, 0.01);
  EXPECT_NEAR(r.trajectory.column("z").back(), 0.0, 1e-3);  // T is held between 1 ms ticks
}

TEST(Planar, ExerciseDHeightThenWholeSystem) {
  const Scene h = planar_scene("{mode: height}", {waypoint(0, 0, 0, 0), waypoint(1, 0, 0, 2)}, 8.0);
  const SimulationResult rh = simulate(h);
  EXPECT_NEAR(rh.trajectory.column("z").back(), 2.0, 0.02);
  EXPECT_NEAR(rh.trajectory.column("x").back(), 0.0, 1e-9);
  const Scene f = planar_scene("{mode: full}", {waypoint(0, 0, 0, 0), waypoint(1, 2, 0, 1), waypoint(10, -1, 0, 3)}, 20.0);
  const SimulationResult rf = simulate(f);
  ASSERT_FALSE(rf.diverged);
  const auto& t = rf.trajectory;
  const size_t at10 = 9990;
  EXPECT_NEAR(t.column("x")[at10], 2.0, 0.05);
  EXPECT_NEAR(t.column("z")[at10], 1.0, 0.05);
  EXPECT_NEAR(t.column("x").back(), -1.0, 0.05);
  EXPECT_NEAR(t.column("z").back(), 3.0, 0.05);
}

TEST(Planar, BadSectionsNameTheField) {
  const auto run = [](const std::string& y) { return simulate(planar_scene(y, {waypoint(0, 0, 0, 0)}, 0.1)); };
  EXPECT_THROW(run("{mode: pich}"), InputError);
  EXPECT_THROW(run("{mode: open_loop}"), InputError);  // no inputs
  EXPECT_THROW(run("{mode: pitch, gains: {pitch_rate: {kd: 1}}}"), InputError);
  EXPECT_THROW(run("{mode: pitch, mass_kg: -1}"), InputError);
  try {
    run("mode: pitch\ngains:\n  pich: {kp: 1}\n");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:3: field 'planar.gains.pich'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'pitch'"), std::string::npos) << m;
  }
}

TEST(Planar, ColumnsAddPlanarStates) {
  const SimulationResult r = simulate(planar_scene("{mode: pitch}", {waypoint(0, 0, 0, 0)}, 0.01));
  for (const char* c : {"t", "x", "z", "pitch", "w1", "w4_cmd", "tau_y", "x_p", "z_p", "theta", "theta_ref", "T", "tau"}) {
    EXPECT_TRUE(r.trajectory.has(c)) << c;
  }
  // Rotor speeds for the renderer: hover speed of the quad at T = m g.
  EXPECT_NEAR(r.trajectory.column("w1")[0], std::sqrt(0.5 * 9.81 / (4 * 5.57e-6)), 1e-6);
}

}  // namespace
}  // namespace rotorlab
