#pragma once
// Simulator: runs a scene. For the multirotor model each dynamics step is
//   reference -> controller (every controller period, output held) -> motors -> mixer -> rigid body,
// integrated with the scene's integrator (RK4 default). The planar model (scene.model == kPlanar) is
// dispatched to planar_simulator.h.
//
// Logging: one row every log_period_s (0: every dynamics step) with trajectory_columns(N) (planar scenes
// add planar columns, see planar_simulator.h).
// Divergence: a non-finite state, |position| > 1e4 m, |velocity| > 1e3 m/s or |body rate| > 1e3 rad/s stops
// the run with diverged = true, diverged_at_s and a message naming the time; rows logged so far are kept.
// The multirotor loop checks at every controller tick, log row and the last step (so diverged_at_s is on
// that grid); the planar loop checks every dynamics step.
// Bad controller or planar sections throw InputError (file:line, field).
#include <string>
#include <vector>

#include "core/rotations.h"
#include "core/stop_request.h"
#include "sim/forces/force_element.h"
#include "sim/spec/scene.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct SimulationResult {
  TrajectoryTable trajectory;
  bool diverged = false;
  double diverged_at_s = 0.0;
  std::string message;
};

struct SimulateOptions {
  bool log = true;
  // Force elements acting after the rotors' (contact, ground effect, pushes in tests); multirotor only.
  ForceElementList force_elements;
  // Polled every kStopPollSteps dynamics steps (app/ sets it on Ctrl-C): the run throws Interrupted.
  const StopRequest* stop = nullptr;
};
constexpr long long kStopPollSteps = 4096;

SimulationResult simulate(const Scene& scene, const SimulateOptions& options = {});

// The CSV contract, in order: t, x, y, z, vx, vy, vz, qw, qx, qy, qz, roll, pitch, yaw, p, q, r,
// w1..wN, w1_cmd..wN_cmd, x_ref, y_ref, z_ref, yaw_ref, thrust, tau_x, tau_y, tau_z.
std::vector<std::string> trajectory_columns(size_t rotor_count);
// Every column simulate(scene) logs (the contract's, the arm's, the force elements', the controller's
// extra channels), found without running it: what the scene's render section may draw from.
std::vector<std::string> simulated_columns(const Scene& scene);

// Divergence check used by both models: empty if fine, else the reason.
std::string divergence_reason(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s,
                              const Eigen::Vector3d& rates_rad_s, bool all_finite);
// Stops `result` as diverged at t_s: message "simulation diverged at t = T s: REASON".
void mark_diverged(SimulationResult& result, double t_s, const std::string& reason);

// The time grid of a run in dynamics steps, used by both models: the controller and log periods are
// rounded to whole steps (at least one; log_period_s = 0 logs every step). Throws InputError starting with
// `where` when the steps or rows exceed work_limits() (core/work_limits.h) or the run would log one row.
struct StepGrid {
  long long total_steps = 0;    // duration_s / dynamics_step_s
  long long control_every = 1;  // controller tick every this many steps
  long long log_every = 1;      // log row every this many steps
};
StepGrid step_grid(const SimulationConfig& config, const std::string& where = "simulation");
// Throws InputError when the log's rows x `columns` doubles exceed the memory budget (core/work_limits.h),
// before the first step: a log within the row limit but too wide for memory is refused with the number,
// starting with config.log_rows_where (the scene file, line and key that set the rows).
void check_log_memory(const SimulationConfig& config, const StepGrid& grid, size_t columns);

}  // namespace rotorlab
