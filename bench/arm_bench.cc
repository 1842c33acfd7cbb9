// Aerial manipulator speed. (1) Closed loop, scenes/aerial_manipulator.yaml (quad_x + 2-DoF arm: cascade
// PID, arm PID with gravity compensation, motors, rotor forces, joint forces, RK4 over the multibody tree),
// logging off, one core: steps per CPU second (target >= 300,000). (2) The same vehicle + 2-link arm open
// loop, RK4 at 1 ms, sim/dynamics/multibody.h against MuJoCo's mj_step (RK4) when MuJoCo was found at configure
// time: steps per CPU second of each and their ratio (target >= 10x). Both sides integrate the same model
// (tests/support/arm_mjcf.h writes it; tests/sim/dynamics/multibody_mujoco_test.cc checks they agree to 1e-6), with the
// same inputs each step, the same RK4 at 1 ms, on one thread; a step is one call of the library's own step
// (rk4_step over Multibody::derivative plus the quaternion renormalisation; mj_step).
// `bench_arm_bench --once`: the closed loop simulated once and kOnceSteps open-loop steps of each, no
// timing: for exact instruction counts under `valgrind --tool=callgrind` (inclusive cost of
// closed_loop_once, rotorlab_open_loop_steps and mujoco_open_loop_steps).
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "sim/dynamics/integrator.h"
#include "sim/dynamics/multibody.h"
#include "sim/loader/load_scene.h"
#include "sim/model/model.h"
#include "sim/run/simulator.h"
#include "tests/support/test_arm.h"

#ifdef ROTORLAB_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/arm_mjcf.h"
#endif

namespace {

constexpr long long kOnceSteps = 2000;
constexpr double kStepS = 1e-3;

double cpu_now_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

rotorlab::Scene arm_scene() {
  return rotorlab::load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/aerial_manipulator.yaml");
}

rotorlab::SimulateOptions no_log() {
  rotorlab::SimulateOptions options;
  options.log = false;
  return options;
}

[[gnu::noinline]] bool closed_loop_once(const rotorlab::Scene& scene) { return rotorlab::simulate(scene, no_log()).diverged; }

void closed_loop() {
  const rotorlab::Scene scene = arm_scene();
  const long long steps_per_run = std::llround(scene.simulation.duration_s / scene.simulation.dynamics_step_s);
  closed_loop_once(scene);  // warm up
  const double start = cpu_now_s();
  int runs = 0;
  bool diverged = false;
  do {
    diverged |= closed_loop_once(scene);
    ++runs;
  } while (cpu_now_s() - start < 2.0);
  const double steps = static_cast<double>(steps_per_run) * runs;
  std::printf("aerial_manipulator closed-loop RK4 steps per CPU second (logging off): %.0f  (%d runs of %lld steps%s)\n",
              steps / (cpu_now_s() - start), runs, steps_per_run, diverged ? ", DIVERGED" : "");
}

// The open-loop inputs at step k: a constant body-frame force (upwards, 1.4 g of thrust on the 1.2 kg
// base + 0.2 kg arm: it climbs) and two sinusoidal joint torques. The torques are tabulated before any
// step is timed or counted (kInputSteps of them, then repeated), so that neither library's figure includes
// the two sin/cos calls that make its inputs.
double thrust_N() { return 1.4 * 9.81; }
constexpr long long kInputSteps = 1 << 14;
struct JointInputs {
  double shoulder_N_m, elbow_N_m;
};
const std::vector<JointInputs>& joint_inputs() {
  static const std::vector<JointInputs> table = [] {
    std::vector<JointInputs> t(static_cast<size_t>(kInputSteps));
    for (long long k = 0; k < kInputSteps; ++k) {
      const double t_s = static_cast<double>(k) * kStepS;
      t[static_cast<size_t>(k)] = JointInputs{0.03 * std::sin(2.5 * t_s), -0.015 * std::cos(3.1 * t_s)};
    }
    return t;
  }();
  return table;
}
const JointInputs& inputs_at(long long k) { return joint_inputs()[static_cast<size_t>(k % kInputSteps)]; }

class RotorlabOpenLoop {
 public:
  RotorlabOpenLoop()
      : tree_(rotorlab::test::kTestBaseMassKg, rotorlab::test::test_base_inertia(),
              rotorlab::arm_links(rotorlab::test::two_link_arm()), 9.81),
        x_(rotorlab::PlantVector::Zero(layout_.size())),
        tau_(2) {
    rotorlab::StateLayout::set_quaternion(x_, Eigen::Quaterniond::Identity());
    wrench_ << 0.0, 0.0, 0.0, 0.0, 0.0, thrust_N();
  }
  void step(long long k) {
    using rotorlab::PlantVector;
    const JointInputs& in = inputs_at(k);
    tau_ << in.shoulder_N_m, in.elbow_N_m;
    const auto f = [&](double, const PlantVector& xs, PlantVector& xdot) { tree_.derivative(layout_, xs, wrench_, tau_, xdot); };
    rotorlab::rk4_step(f, static_cast<double>(k) * kStepS, kStepS, x_);
    rotorlab::StateLayout::quaternion_coeffs(x_).normalize();
  }

 private:
  rotorlab::Multibody tree_;
  rotorlab::StateLayout layout_{2, 0};
  rotorlab::PlantVector x_;
  rotorlab::SpatialVector wrench_;
  rotorlab::JointVector tau_;
};

[[gnu::noinline]] void rotorlab_open_loop_steps(RotorlabOpenLoop& run, long long first, long long count) {
  for (long long k = first; k < first + count; ++k) run.step(k);
}

// Steps per CPU second of `steps(first, count)` (called in batches until 2 s of CPU time have gone).
template <class Steps>
double steps_per_cpu_s(const Steps& steps) {
  const double start = cpu_now_s();
  long long done = 0;
  do {
    steps(done, 10000);
    done += 10000;
  } while (cpu_now_s() - start < 2.0);
  return static_cast<double>(done) / (cpu_now_s() - start);
}

#ifdef ROTORLAB_HAVE_MUJOCO
class MujocoOpenLoop {
 public:
  MujocoOpenLoop() {
    using namespace rotorlab;
    const std::string path =
        (std::filesystem::temp_directory_path() / ("rotorlab_arm_bench_" + std::to_string(::getpid()) + ".xml")).string();
    std::ofstream(path) << test::arm_mjcf(test::two_link_arm(), test::kTestBaseMassKg, test::test_base_inertia(), 9.81, kStepS);
    char error[1000] = "";
    m_ = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    std::filesystem::remove(path);
    if (m_ == nullptr) {
      std::printf("MuJoCo could not load the model: %s\n", error);
      return;
    }
    d_ = mj_makeData(m_);
    d_->ctrl[2] = thrust_N();  // body-frame z force at the CoG (tests/support/arm_mjcf.h's actuators)
  }
  ~MujocoOpenLoop() {
    if (d_ != nullptr) mj_deleteData(d_);
    if (m_ != nullptr) mj_deleteModel(m_);
  }
  MujocoOpenLoop(const MujocoOpenLoop&) = delete;
  MujocoOpenLoop& operator=(const MujocoOpenLoop&) = delete;
  bool loaded() const { return m_ != nullptr; }
  void step(long long k) {
    const JointInputs& in = inputs_at(k);
    d_->ctrl[6] = in.shoulder_N_m;
    d_->ctrl[7] = in.elbow_N_m;
    mj_step(m_, d_);
  }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

[[gnu::noinline]] void mujoco_open_loop_steps(MujocoOpenLoop& run, long long first, long long count) {
  for (long long k = first; k < first + count; ++k) run.step(k);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  const bool once = argc > 1 && std::string(argv[1]) == "--once";
  joint_inputs();  // tabulated before anything is counted
  RotorlabOpenLoop ours_run;
#ifdef ROTORLAB_HAVE_MUJOCO
  MujocoOpenLoop theirs_run;
  if (!theirs_run.loaded()) return 1;
#endif
  if (once) {
    std::printf("aerial_manipulator closed loop simulated once%s\n", closed_loop_once(arm_scene()) ? ", DIVERGED" : "");
    rotorlab_open_loop_steps(ours_run, 0, kOnceSteps);
#ifdef ROTORLAB_HAVE_MUJOCO
    mujoco_open_loop_steps(theirs_run, 0, kOnceSteps);
#endif
    std::printf("vehicle + 2-link arm, open loop RK4 1 ms: %lld steps of each\n", kOnceSteps);
    return 0;
  }
  closed_loop();
  const double ours = steps_per_cpu_s([&](long long first, long long count) { rotorlab_open_loop_steps(ours_run, first, count); });
  std::printf("vehicle + 2-link arm, open loop RK4 1 ms: rotorlab %.0f steps per CPU second\n", ours);
#ifdef ROTORLAB_HAVE_MUJOCO
  const double theirs = steps_per_cpu_s([&](long long first, long long count) { mujoco_open_loop_steps(theirs_run, first, count); });
  std::printf("vehicle + 2-link arm, open loop RK4 1 ms: MuJoCo %s %.0f steps per CPU second; rotorlab / MuJoCo = %.1fx\n",
              mj_versionString(), theirs, ours / theirs);
#else
  std::printf("MuJoCo not found at configure time (libmujoco-dev): no comparison\n");
#endif
  return 0;
}
