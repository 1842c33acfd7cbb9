#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "sim/controller_registry.h"
#include "sim/integrator.h"
#include "sim/multirotor_channels.h"
#include "sim/multirotor_run.h"
#include "sim/planar_simulator.h"
#include "sim/reference.h"

namespace rotorlab {
namespace {

SimulationResult simulate_multirotor(const Scene& scene, const SimulateOptions& options) {
  MultirotorRun run(scene, options);
  SimulationResult result;
  result.trajectory = run.empty_trajectory();
  while (run.advance(result)) {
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

StepGrid step_grid(const SimulationConfig& config) {
  const double h = config.dynamics_step_s;
  const auto whole_steps = [h](double interval_s) { return std::max(1LL, std::llround(interval_s / h)); };
  StepGrid grid;
  grid.total_steps = std::llround(config.duration_s / h);
  grid.control_every = whole_steps(config.controller_period_s);
  grid.log_every = config.log_period_s > 0.0 ? whole_steps(config.log_period_s) : 1;
  return grid;
}

std::vector<std::string> trajectory_columns(size_t rotor_count) {
  TrajectorySchema schema;
  const MultirotorChannels channels(schema, static_cast<Eigen::Index>(rotor_count));
  return schema.column_names();
}

SimulationResult simulate(const Scene& scene, const SimulateOptions& options) {
  if (scene.model == ModelKind::kPlanar) return simulate_planar(scene, options);
  return simulate_multirotor(scene, options);
}

}  // namespace rotorlab
