#include "sim/run/planar_simulator.h"

#include <cmath>
#include <utility>

#include "core/angles.h"
#include "core/rotations.h"
#include "sim/dynamics/integrator.h"
#include "sim/model/mixer.h"
#include "sim/reference/reference.h"
#include "sim/run/multirotor_channels.h"

namespace rotorlab {
namespace {

// 0 before the first entry; then steps, or straight lines between entries (ramps; a sine as many entries).
double pitch_at(const PlanarSetup& setup, double t_s) {
  const auto& r = setup.pitch_reference;
  double theta = 0.0;
  for (size_t i = 0; i < r.size(); ++i) {
    if (t_s < r[i].t_s - 1e-12) break;
    theta = r[i].theta_rad;
    if (setup.pitch_linear && i + 1 < r.size() && t_s < r[i + 1].t_s) {
      const double s = (t_s - r[i].t_s) / (r[i + 1].t_s - r[i].t_s);
      theta += s * (r[i + 1].theta_rad - r[i].theta_rad);
    }
  }
  return theta;
}

PlanarInput input_at(const PlanarSetup& setup, double t_s) {
  PlanarInput u = setup.inputs.front().u;
  for (const auto& in : setup.inputs) {
    if (t_s >= in.t_s - 1e-12) u = in.u;
  }
  return u;
}

// The planar model's own channels, after the multirotor ones.
struct PlanarChannels {
  TrajectorySchema::Handle x_p, z_p, theta, theta_ref, thrust, torque;
  // In the position and full modes the pitch reference is the position loop's output, not the scene's: its
  // group "control" tells analyze it is no commanded step (trajectory/step_metrics.h).
  PlanarChannels(TrajectorySchema& s, PlanarMode mode)
      : x_p(s.add({"x_p", "m", ChannelKind::kPosition, "planar", "planar model position, x"})),
        z_p(s.add({"z_p", "m", ChannelKind::kPosition, "planar", "planar model position, z down (z = -z_p)"})),
        theta(s.add({"theta", "rad", ChannelKind::kAngle, "planar", "planar model pitch"})),
        theta_ref(s.add(mode == PlanarMode::kPosition || mode == PlanarMode::kFull
                            ? Channel{"theta_ref", "rad", ChannelKind::kAngle, "control", "pitch the position loop asks for"}
                            : Channel{"theta_ref", "rad", ChannelKind::kAngle, "planar", "planar model pitch reference"})),
        thrust(s.add({"T", "N", ChannelKind::kForce, "planar", "planar model thrust"})),
        torque(s.add({"tau", "N m", ChannelKind::kTorque, "planar", "planar model pitch torque"})) {}
};

// The planar state as the 6-DoF State the multirotor channels log: x, z up (z_p is down), pitch theta.
// 0.0 - v, not -v: no "-0" in the CSV.
State logged_state(const PlanarState& x, double t_s, const RotorVector& speeds_rad_s) {
  State s;
  s.t_s = t_s;
  s.position_m = Eigen::Vector3d(x[0], 0.0, 0.0 - x[1]);
  s.velocity_m_s = Eigen::Vector3d(x[3], 0.0, 0.0 - x[4]);
  s.attitude = Eigen::Quaterniond(std::cos(0.5 * x[2]), 0.0, std::sin(0.5 * x[2]), 0.0);  // theta about +y
  s.roll_pitch_yaw_rad = Eigen::Vector3d(0.0, x[2], 0.0);
  s.body_rates_rad_s = Eigen::Vector3d(0.0, x[5], 0.0);
  s.rotor_speeds_rad_s = speeds_rad_s;
  return s;
}

}  // namespace

std::vector<std::string> planar_trajectory_columns(const Scene& scene) {
  TrajectorySchema schema;
  const MultirotorChannels channels(schema, static_cast<Eigen::Index>(scene.airframe.rotors.size()));
  const PlanarChannels planar(schema, scene.planar.mode);
  return schema.column_names();
}

SimulationResult simulate_planar(const Scene& scene, const SimulateOptions& options) {
  const PlanarSetup& setup = scene.planar;
  const PlanarModel model(setup.parameters);
  PlanarController controller(setup.parameters, setup.mode, setup.gains);
  const Reference reference(scene.reference);
  const size_t n = scene.airframe.rotors.size();
  std::unique_ptr<InverseMixer> mixer;
  if (n > 0) mixer = std::make_unique<InverseMixer>(scene.airframe.rotors);

  SimulationResult result;
  TrajectorySchema schema;
  const MultirotorChannels channels(schema, static_cast<Eigen::Index>(n));
  const PlanarChannels planar(schema, setup.mode);
  result.trajectory = TrajectoryTable(schema);
  RowWriter row(schema);
  const SimulationConfig& cfg = scene.simulation;
  const double h = cfg.dynamics_step_s;
  const StepGrid grid = step_grid(cfg);
  if (options.log) check_log_memory(cfg, grid, schema.channels().size());

  PlanarState x;
  const InitialState& init = scene.initial;
  x << init.position_m.x(), -init.position_m.z(), init.roll_pitch_yaw_rad.y(), init.velocity_m_s.x(),
      -init.velocity_m_s.z(), init.body_rates_rad_s.y();
  PlanarInput u;
  PlanarReference ref;
  const bool commands_x = setup.mode == PlanarMode::kPosition || setup.mode == PlanarMode::kFull;
  const bool commands_height = setup.mode == PlanarMode::kHeight || setup.mode == PlanarMode::kFull;
  double theta_ref = 0.0;
  const auto f = [&](double, const PlanarState& s, PlanarState& d) { d = model.derivative(s, u); };
  for (long long k = 0;; ++k) {
    if (k % kStopPollSteps == kStopPollSteps - 1) throw_if_stopped(options.stop);
    const double t = static_cast<double>(k) * h;
    const std::string why = divergence_reason(Eigen::Vector3d(x[0], 0.0, x[1]), Eigen::Vector3d(x[3], 0.0, x[4]),
                                              Eigen::Vector3d(0.0, x[5], 0.0), x.allFinite());
    if (!why.empty()) {
      mark_diverged(result, t, why);
      return result;
    }
    if (k % grid.control_every == 0) {
      const ReferenceSample r = reference.at(t);
      ref.x_m = r.position_m.x();
      ref.height_m = r.position_m.z();
      ref.theta_rad = pitch_at(setup, t);
      if (setup.mode == PlanarMode::kOpenLoop) {
        u = input_at(setup, t);
        theta_ref = 0.0;
      } else {
        u = controller.update(x, ref, static_cast<double>(grid.control_every) * h, theta_ref);
      }
    }
    if (options.log && k % grid.log_every == 0) {
      RotorVector w = RotorVector::Zero(static_cast<Eigen::Index>(n));
      if (mixer) w = mixer->speeds(u.thrust_N, Eigen::Vector3d(0.0, u.torque_N_m, 0.0));
      ReferenceSample logged_ref;
      // On an axis no loop of the mode commands (x in the height mode, both in the open loop), the logged
      // reference is the state itself, not the scene's waypoints that nothing follows there: analyze finds
      // no step on it and the plots draw no reference line for it.
      logged_ref.position_m = Eigen::Vector3d(commands_x ? ref.x_m : x[0], 0.0, commands_height ? ref.height_m : -x[1]);
      ControlOutput logged_out;
      logged_out.thrust_N = u.thrust_N;
      logged_out.torque_N_m = Eigen::Vector3d(0.0, u.torque_N_m, 0.0);
      channels.write(logged_state(x, t, w), w, logged_ref, logged_out, row);  // real = commanded (no motors)
      using Value = std::pair<TrajectorySchema::Handle, double>;
      for (const Value& hv : {Value{planar.x_p, x[0]}, Value{planar.z_p, x[1]}, Value{planar.theta, x[2]},
                              Value{planar.theta_ref, theta_ref}, Value{planar.thrust, u.thrust_N},
                              Value{planar.torque, u.torque_N_m}}) {
        row.set(hv.first, hv.second);
      }
      result.trajectory.append(row.row());
    }
    if (k >= grid.total_steps) break;
    integrate_step(cfg.integrator, f, t, h, x);
  }
  return result;
}

}  // namespace rotorlab
