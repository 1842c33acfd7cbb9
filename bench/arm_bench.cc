// Aerial manipulator speed. (1) Closed loop, scenes/aerial_manipulator.yaml (quad_x + 2-DoF arm: cascade
// PID, arm PID with gravity compensation, motors, rotor forces, joint forces, RK4 over the multibody tree),
// logging off, one core: steps per CPU second (target >= 300,000). (2) The same vehicle + 2-link arm open
// loop, RK4 at 1 ms, sim/multibody.h against MuJoCo's mj_step (RK4) when MuJoCo was found at configure
// time: steps per CPU second of each and their ratio (target >= 10x).
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "sim/integrator.h"
#include "sim/model.h"
#include "sim/multibody.h"
#include "sim/simulator.h"
#include "tests/sim/test_arm.h"

#ifdef ROTORLAB_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/sim/arm_mjcf.h"
#endif

namespace {

double cpu_now_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void closed_loop() {
  const rotorlab::Scene scene = rotorlab::load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/aerial_manipulator.yaml");
  const long long steps_per_run = std::llround(scene.simulation.duration_s / scene.simulation.dynamics_step_s);
  rotorlab::SimulateOptions options;
  options.log = false;
  rotorlab::simulate(scene, options);  // warm up
  const double start = cpu_now_s();
  int runs = 0;
  bool diverged = false;
  do {
    diverged |= rotorlab::simulate(scene, options).diverged;
    ++runs;
  } while (cpu_now_s() - start < 2.0);
  const double steps = static_cast<double>(steps_per_run) * runs;
  std::printf("aerial_manipulator closed-loop RK4 steps per CPU second (logging off): %.0f  (%d runs of %lld steps%s)\n",
              steps / (cpu_now_s() - start), runs, steps_per_run, diverged ? ", DIVERGED" : "");
}

// Steps per CPU second of `step` (called in batches until 2 s of CPU time have gone).
template <class Step>
double steps_per_cpu_s(const Step& step) {
  const double start = cpu_now_s();
  long long steps = 0;
  do {
    for (int i = 0; i < 10000; ++i) step(steps + i);
    steps += 10000;
  } while (cpu_now_s() - start < 2.0);
  return static_cast<double>(steps) / (cpu_now_s() - start);
}

double rotorlab_open_loop() {
  using namespace rotorlab;
  const ArmConfig arm = test::two_link_arm();
  const Multibody tree(test::kTestBaseMassKg, test::test_base_inertia(), arm_links(arm), 9.81);
  const StateLayout layout(2, 0);
  PlantVector x = PlantVector::Zero(layout.size());
  StateLayout::set_quaternion(x, Eigen::Quaterniond::Identity());
  SpatialVector wrench;
  wrench << 0.0, 0.0, 0.0, 0.0, 0.0, 1.4 * 9.81;
  JointVector tau(2);
  const double h = 1e-3;
  return steps_per_cpu_s([&](long long step) {
    const double k = static_cast<double>(step);
    tau << 0.03 * std::sin(2.5 * k * h), -0.015 * std::cos(3.1 * k * h);
    const auto f = [&](double, const PlantVector& xs, PlantVector& xdot) { tree.derivative(layout, xs, wrench, tau, xdot); };
    rk4_step(f, k * h, h, x);
    StateLayout::quaternion_coeffs(x).normalize();
  });
}

}  // namespace

int main() {
  closed_loop();
  const double ours = rotorlab_open_loop();
  std::printf("vehicle + 2-link arm, open loop RK4 1 ms: rotorlab %.0f steps per CPU second\n", ours);
#ifdef ROTORLAB_HAVE_MUJOCO
  using namespace rotorlab;
  const std::string path = (std::filesystem::temp_directory_path() / ("rotorlab_arm_bench_" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << test::arm_mjcf(test::two_link_arm(), test::kTestBaseMassKg, test::test_base_inertia(), 9.81, 1e-3);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  if (m == nullptr) {
    std::printf("MuJoCo could not load the model: %s\n", error);
    return 1;
  }
  mjData* d = mj_makeData(m);
  d->ctrl[2] = 1.4 * 9.81;
  const double theirs = steps_per_cpu_s([&](long long step) {
    const double k = static_cast<double>(step);
    d->ctrl[6] = 0.03 * std::sin(2.5 * k * 1e-3);
    d->ctrl[7] = -0.015 * std::cos(3.1 * k * 1e-3);
    mj_step(m, d);
  });
  std::printf("vehicle + 2-link arm, open loop RK4 1 ms: MuJoCo %s %.0f steps per CPU second; rotorlab / MuJoCo = %.1fx\n",
              mj_versionString(), theirs, ours / theirs);
  mj_deleteData(d);
  mj_deleteModel(m);
#else
  std::printf("MuJoCo not found at configure time (libmujoco-dev): no comparison\n");
#endif
  return 0;
}
