#pragma once
// Example student controller: a small-angle PD position + PD attitude controller.
// It shows everything a new controller needs:
//   * a class deriving from Controller (controller.h) with update(state, reference, dt),
//   * a plain struct for its gains (PdHoverGains), no YAML in the controller,
//   * a reader read_pd_hover_controller(section, scene) in sim/loader/pd_hover_reader.cc that checks and
//     reads its own keys into that struct when the scene loads, and returns a maker holding it,
//   * one line X("pd_hover", read_pd_hover_controller) in sim/loader/controller_registry.cc.
// Scene: scenes/student_controller.yaml. Keys (defaults): kp_position 2.0 [1/s^2], kd_position 2.5 [1/s],
// kp_attitude 60 [1/s^2], kd_attitude 12 [1/s], max_tilt_rad 0.4.
#include <memory>
#include <vector>

#include "sim/control/controller.h"
#include "sim/model/airframe.h"
#include "sim/model/mixer.h"

namespace rotorlab {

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
  ControlOutput update(const State& s, const ReferenceSample& ref, double dt_s) override;


 private:
  Airframe airframe_;
  PdHoverGains gains_;
  InverseMixer inverse_mixer_;
};

}  // namespace rotorlab
