#pragma once
// The loops `rotorlab tune` can tune, and the gains it changes (Drake-style block: data, no YAML).
//
// 6-DoF cascade PID (sim/control/cascade_pid_controller.h): per axis group, z and yaw separate, inner -> outer:
//   rate -> attitude -> velocity -> position     (roll/pitch and x/y: both axes get the same kp)
//   yaw_rate -> yaw                              (axis z of rate and attitude)
//   vz -> z                                      (axis z of velocity and position)
// Planar exercises B-D (sim/planar/planar_controller.h): pitch_rate -> pitch (B), vx -> x (C, around the pitch
// loop), vz -> height (D); only pitch, x and height are targets, each tuned with its inner loop.
// Each loop has a step experiment: a step of `step_size` in its own channel (the column analyze reads),
// everything else held (sim/tune/tune_experiment.h).
#include <string>
#include <vector>

#include "sim/control/cascade_pid_controller.h"
#include "sim/planar/planar_controller.h"

namespace rotorlab {

// The gains of a tunable scene: the cascade's or the planar exercises' (one of them is used).
struct TunableGains {
  bool planar = false;
  CascadePidConfig cascade = default_cascade_pid_config();
  PlanarGains planar_gains;
};

struct LoopSpec {
  std::string name;        // target name on the command line: "attitude"
  std::string channel;     // step-response channel of its experiment: "pitch" (column pitch and pitch_ref)
  std::string unit;        // of the channel: "rad", "rad/s", "m", "m/s"
  std::string inner;       // the loop it commands ("" for the innermost: it drives the motors directly)
  bool target = true;      // may be given to --target (planar inner loops are tuned with their outer one)
  // Tuned as a pair with its inner loop (when that one is no target of its own): outer P around inner P
  // around the integrator between them (attitude/rate, position/velocity, ...). The velocity loop is not:
  // its inner loop is the attitude, a lag, not the derivative of its output.
  bool pair = false;
  double step_size = 0.0;  // experiment step, channel units
  std::string gain_key;    // the scene key of its kp: "controller.attitude.kp", "planar.gains.pitch.kp"
};

// The loops of a model kind (planar or the 6-DoF cascade), innermost first within each chain.
const std::vector<LoopSpec>& loop_specs(bool planar);
// The loop named `name`, or nullptr.
const LoopSpec* find_loop(bool planar, const std::string& name);
// Names allowed as targets, "a, b, c" (for messages).
std::string target_names(bool planar);
// How many loops lie inside `loop` (0: innermost): tuning goes in this order.
int loop_depth(bool planar, const std::string& loop);

// The loop's proportional gain (x/y loops read axis 0) and setting it (x/y loops set both axes).
double loop_kp(const TunableGains& gains, const std::string& loop);
void set_loop_kp(TunableGains& gains, const std::string& loop, double kp);
// Its integral gain (not tuned: named when it adds overshoot).
double loop_ki(const TunableGains& gains, const std::string& loop);
// The three numbers written at the loop's gain_key (a 6-DoF [x, y, z] vector, or one planar number).
std::vector<double> gain_key_values(const TunableGains& gains, const std::string& loop);

}  // namespace rotorlab
