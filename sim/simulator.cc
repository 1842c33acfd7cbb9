#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "sim/controller_registry.h"
#include "sim/integrator.h"
#include "sim/multirotor_channels.h"
#include "sim/multirotor_plant.h"
#include "sim/planar_simulator.h"
#include "sim/reference.h"

namespace rotorlab {
namespace {

State state_of(const StateLayout& layout, const PlantVector& x, double t_s) {
  State s;
  s.t_s = t_s;
  s.position_m = StateLayout::position(x);
  s.velocity_m_s = StateLayout::velocity(x);
  s.attitude = StateLayout::quaternion(x);
  s.roll_pitch_yaw_rad = roll_pitch_yaw(s.attitude);
  s.body_rates_rad_s = StateLayout::body_rates(x);
  s.rotor_speeds_rad_s = layout.rotor_speeds(x);
  return s;
}

SimulationResult simulate_multirotor(const Scene& scene, const SimulateOptions& options) {
  const Airframe& airframe = scene.airframe;
  const SimulationConfig& cfg = scene.simulation;
  const MultirotorPlant plant(airframe, scene.world, options.force_elements);
  const Reference reference(scene.reference);
  const std::unique_ptr<Controller> controller = make_controller(scene);
  const Eigen::Index n = plant.rotor_count();

  SimulationResult result;
  TrajectorySchema schema;
  const MultirotorChannels channels(schema, n);
  result.trajectory = TrajectoryTable(schema.column_names());
  RowWriter row(schema);

  const double h = cfg.dynamics_step_s;
  const StepGrid grid = step_grid(cfg);
  const double control_dt = static_cast<double>(grid.control_every) * h;

  PlantVector x = plant.initial_state(scene.initial, std::min(hover_speed_rad_s(airframe),
                                                              airframe.rotors[0].max_speed_rad_s));
  controller->reset(state_of(plant.layout(), x, 0.0));
  ControlOutput out;
  RotorVector command(n);
  ReferenceSample ref;
  const auto f = [&](double t_s, const PlantVector& xs, PlantVector& xdot) {
    plant.derivative(t_s, xs, command, xdot);
  };
  for (long long k = 0;; ++k) {
    const double t_s = static_cast<double>(k) * h;
    const bool control_tick = (k % grid.control_every) == 0;
    const bool log_tick = options.log && (k % grid.log_every) == 0;
    if (control_tick || log_tick || k >= grid.total_steps) {
      State s = state_of(plant.layout(), x, t_s);
      const std::string why = divergence_reason(s.position_m, s.velocity_m_s, s.body_rates_rad_s,
                                                x.allFinite());
      if (!why.empty()) {
        mark_diverged(result, t_s, why);
        return result;
      }
      if (control_tick) {
        ref = reference.at(t_s);
        out = controller->update(s, ref, control_dt);
        command = plant.motors().saturate(out.rotor_speed_cmd_rad_s);
        plant.settle_ideal_motors(x, command);
        s.rotor_speeds_rad_s = plant.layout().rotor_speeds(x);  // ideal motors jump to the command; nothing else moved
      }
      if (log_tick) {
        channels.write(s, command, ref, out, row);
        result.trajectory.append(row.row());
      }
    }
    if (k >= grid.total_steps) break;
    integrate_step(cfg.integrator, f, t_s, h, x);
    MultirotorPlant::normalize(x);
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
