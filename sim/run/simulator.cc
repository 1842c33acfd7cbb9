#include "sim/run/simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/format_number.h"
#include "core/input_error.h"
#include "core/stage_hook.h"
#include "core/work_limits.h"
#include "sim/dynamics/integrator.h"
#include "sim/reference/reference.h"
#include "sim/run/multirotor_channels.h"
#include "sim/run/multirotor_run.h"
#include "sim/run/planar_simulator.h"
#include "sim/spec/controller_spec.h"

namespace rotorlab {
namespace {

SimulationResult simulate_multirotor(const Scene& scene, const SimulateOptions& options) {
  MultirotorRun run(scene, options);
  SimulationResult result;
  result.trajectory = run.empty_trajectory();
  for (long long k = 1; run.advance(result); ++k) {
    if (k % kStopPollSteps == 0) {
      reached_stage("steps");
      throw_if_stopped(options.stop);
    }
  }
  return result;
}

}  // namespace

std::string divergence_reason(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s,
                              const Eigen::Vector3d& rates_rad_s, bool all_finite) {
  if (!all_finite) return "the state is not finite (NaN or Inf)";
  // Fast path (every controller tick): no string, no stream.
  if (position_m.squaredNorm() <= 1e8 && velocity_m_s.squaredNorm() <= 1e6 && rates_rad_s.squaredNorm() <= 1e6) {
    return std::string();
  }
  std::ostringstream out;
  if (position_m.norm() > 1e4) {
    out << "|position| = " << position_m.norm() << " m > 1e4 m";
  } else if (velocity_m_s.norm() > 1e3) {
    out << "|velocity| = " << velocity_m_s.norm() << " m/s > 1e3 m/s";
  } else if (rates_rad_s.norm() > 1e3) {
    out << "|body rate| = " << rates_rad_s.norm() << " rad/s > 1e3 rad/s";
  }
  return out.str();
}

void mark_diverged(SimulationResult& result, double t_s, const std::string& reason) {
  std::ostringstream out;
  out << "simulation diverged at t = " << t_s << " s: " << reason;
  result.diverged = true;
  result.diverged_at_s = t_s;
  result.message = out.str();
}

StepGrid step_grid(const SimulationConfig& config, const std::string& where) {
  const double h = config.dynamics_step_s;
  const WorkLimits& limits = work_limits();
  const auto whole_steps = [&](double interval_s, const char* key) {
    return std::max(1LL, checked_count(where, interval_s / h, kMaxCount, std::string("dynamics steps per ") + key));
  };
  StepGrid grid;
  grid.total_steps = checked_count(where, config.duration_s / h, limits.max_dynamics_steps,
                                   "dynamics steps (duration_s / dynamics_step_s)");
  grid.control_every = whole_steps(config.controller_period_s, "controller_period_s");
  grid.log_every = config.log_period_s > 0.0 ? whole_steps(config.log_period_s, "log period") : 1;
  const double rows = static_cast<double>(grid.total_steps / grid.log_every) + 1.0;
  check_work(where, rows, limits.max_logged_rows, "logged rows (duration_s / log period + 1)");
  if (rows < 2.0) {
    throw InputError(where + ": the log period (" + format_number(config.log_period_s) + " s) is longer than the " +
                     format_number(config.duration_s) + " s run, which would log only the row at t = 0; allowed: " +
                     "a log period at most duration_s");
  }
  return grid;
}

void check_log_memory(const SimulationConfig& config, const StepGrid& grid, size_t columns) {
  const double rows = static_cast<double>(grid.total_steps / grid.log_every) + 1.0;
  check_table_memory(config.log_rows_where.empty() ? "simulation" : config.log_rows_where, rows,
                     static_cast<double>(columns), "the trajectory log (duration_s / log period + 1 rows)");
}

std::vector<std::string> trajectory_columns(size_t rotor_count) {
  TrajectorySchema schema;
  const MultirotorChannels channels(schema, static_cast<Eigen::Index>(rotor_count));
  return schema.column_names();
}

std::vector<std::string> simulated_columns(const Scene& scene) {
  if (scene.model == ModelKind::kPlanar) return planar_trajectory_columns(scene);
  return MultirotorRun(scene, SimulateOptions{}).empty_trajectory().columns();
}

SimulationResult simulate(const Scene& scene, const SimulateOptions& options) {
  if (scene.model == ModelKind::kPlanar) return simulate_planar(scene, options);
  return simulate_multirotor(scene, options);
}

}  // namespace rotorlab
