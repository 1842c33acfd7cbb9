// Example student controller: a small-angle PD position + PD attitude controller in one file.
// It shows everything a new controller needs:
//   * a class deriving from Controller (controller.h) with update(state, reference, dt),
//   * a plain struct for its gains (PdHoverGains),
//   * a reader read_pd_hover_controller(section, scene) that checks and reads its own keys into that
//     struct when the scene loads, and returns a maker holding it,
//   * one line X("pd_hover", read_pd_hover_controller) in sim/controller_registry.cc.
// Scene: scenes/student_controller.yaml. Keys (defaults): kp_position 2.0 [1/s^2], kd_position 2.5 [1/s],
// kp_attitude 60 [1/s^2], kd_attitude 12 [1/s], max_tilt_rad 0.4.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/controller.h"
#include "sim/controller_spec.h"
#include "sim/mixer.h"
#include "sim/scene.h"
#include "sim/yaml_fields.h"

namespace rotorlab {
namespace {

struct PdHoverGains {
  double kp_position = 2.0, kd_position = 2.5;  // position error -> acceleration
  double kp_attitude = 60.0, kd_attitude = 12.0;  // attitude error -> angular acceleration
  double max_tilt_rad = 0.4;
};

class PdHoverController : public Controller {
 public:
  PdHoverController(const Airframe& airframe, const PdHoverGains& gains)
      : airframe_(airframe), gains_(gains), inverse_mixer_(airframe.rotors) {}

  std::unique_ptr<Controller> clone() const override { return std::make_unique<PdHoverController>(*this); }
  // Logged beside the state: the desired roll and pitch of the small-angle inversion, to plot against
  // the measured ones (trajectory columns roll_d, pitch_d).
  std::vector<Channel> extra_channels() const override {
    return {{"roll_d", "rad", ChannelKind::kAngle, "controller"}, {"pitch_d", "rad", ChannelKind::kAngle, "controller"}};
  }
  ControlOutput update(const State& s, const ReferenceSample& ref, double /*dt_s*/) override {
    const double g = airframe_.gravity_m_s2;
    // Desired acceleration (world) from a PD law on position.
    const Eigen::Vector3d a = gains_.kp_position * (ref.position_m - s.position_m) +
                              gains_.kd_position * (ref.velocity_m_s - s.velocity_m_s) +
                              ref.acceleration_m_s2;
    // Small-angle inversion: pitch tilts thrust to +x_body, negative roll to +y_body.
    const double yaw = s.roll_pitch_yaw_rad.z();
    const double ax_body = std::cos(yaw) * a.x() + std::sin(yaw) * a.y();
    const double ay_body = -std::sin(yaw) * a.x() + std::cos(yaw) * a.y();
    const double tilt = gains_.max_tilt_rad;
    const Eigen::Vector3d attitude_d(std::clamp(-ay_body / g, -tilt, tilt),
                                     std::clamp(ax_body / g, -tilt, tilt), ref.yaw_rad);
    Eigen::Vector3d error = attitude_d - s.roll_pitch_yaw_rad;
    error.z() = wrap_angle_rad(error.z());
    const Eigen::Vector3d alpha = gains_.kp_attitude * error - gains_.kd_attitude * s.body_rates_rad_s;
    ControlOutput out;
    const double tilt_cos = std::max(0.5, std::cos(s.roll_pitch_yaw_rad.x()) * std::cos(s.roll_pitch_yaw_rad.y()));
    out.thrust_N = std::max(0.0, airframe_.mass_kg * (g + a.z()) / tilt_cos);
    out.torque_N_m = airframe_.inertia_kg_m2 * alpha;
    out.rotor_speed_cmd_rad_s = inverse_mixer_.speeds(out.thrust_N, out.torque_N_m);
    out.logged = attitude_d.head<2>();
    return out;
  }

 private:
  Airframe airframe_;
  PdHoverGains gains_;
  InverseMixer inverse_mixer_;
};

}  // namespace

// Registry reader (controller_registry.cc): the section's keys into PdHoverGains, once at load.
ControllerMaker read_pd_hover_controller(const YamlSection& c, const Scene& /*scene*/) {
  c.check_keys({"type", "kp_position", "kd_position", "kp_attitude", "kd_attitude", "max_tilt_rad"});
  PdHoverGains g;
  g.kp_position = c.positive("kp_position", g.kp_position);
  g.kd_position = c.positive("kd_position", g.kd_position);
  g.kp_attitude = c.positive("kp_attitude", g.kp_attitude);
  g.kd_attitude = c.positive("kd_attitude", g.kd_attitude);
  g.max_tilt_rad = c.positive("max_tilt_rad", g.max_tilt_rad);
  return [g](const Scene& scene) { return std::make_unique<PdHoverController>(scene.airframe, g); };
}

}  // namespace rotorlab
