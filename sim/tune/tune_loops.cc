#include "sim/tune/tune_loops.h"

#include <stdexcept>

#include "core/angles.h"

namespace rotorlab {
namespace {

std::vector<LoopSpec> cascade_loops() {
  const double deg = kRadPerDeg;
  return {
      {"rate", "q", "rad/s", "", true, false, 1.0, "controller.rate.kp"},
      {"attitude", "pitch", "rad", "rate", true, true, 10.0 * deg, "controller.attitude.kp"},
      {"velocity", "vx", "m/s", "attitude", true, false, 1.0, "controller.velocity.kp"},
      {"position", "x", "m", "velocity", true, true, 1.0, "controller.position.kp"},
      {"yaw_rate", "r", "rad/s", "", true, false, 1.0, "controller.rate.kp"},
      {"yaw", "yaw", "rad", "yaw_rate", true, true, 30.0 * deg, "controller.attitude.kp"},
      {"vz", "vz", "m/s", "", true, false, 0.5, "controller.velocity.kp"},
      {"z", "z", "m", "vz", true, true, 1.0, "controller.position.kp"},
  };
}

std::vector<LoopSpec> planar_loops() {
  const double deg = kRadPerDeg;
  return {
      {"pitch_rate", "", "rad/s", "", false, false, 0.0, "planar.gains.pitch_rate.kp"},
      {"pitch", "theta", "rad", "pitch_rate", true, true, 10.0 * deg, "planar.gains.pitch.kp"},
      {"vx", "", "m/s", "pitch", false, false, 0.0, "planar.gains.vx.kp"},
      {"x", "x", "m", "vx", true, true, 1.0, "planar.gains.x.kp"},
      {"vz", "", "m/s", "", false, false, 0.0, "planar.gains.vz.kp"},
      {"height", "z", "m", "vz", true, true, 1.0, "planar.gains.height.kp"},
  };
}

// The PidGains a loop's kp lives in, and its axis (xy loops: 0, and 1 as well).
struct Slot {
  PidGains* pid;
  int axis;
  bool both_xy;
};

Slot slot(TunableGains& g, const std::string& loop) {
  CascadePidConfig& c = g.cascade;
  PlanarGains& p = g.planar_gains;
  if (g.planar) {
    if (loop == "pitch_rate") return {&p.pitch_rate, 0, false};
    if (loop == "pitch") return {&p.pitch, 0, false};
    if (loop == "vx") return {&p.vx, 0, false};
    if (loop == "x") return {&p.x, 0, false};
    if (loop == "vz") return {&p.vz, 0, false};
    if (loop == "height") return {&p.height, 0, false};
  } else {
    if (loop == "rate") return {&c.rate, 0, true};
    if (loop == "attitude") return {&c.attitude, 0, true};
    if (loop == "velocity") return {&c.velocity, 0, true};
    if (loop == "position") return {&c.position, 0, true};
    if (loop == "yaw_rate") return {&c.rate, 2, false};
    if (loop == "yaw") return {&c.attitude, 2, false};
    if (loop == "vz") return {&c.velocity, 2, false};
    if (loop == "z") return {&c.position, 2, false};
  }
  throw std::logic_error("no tunable loop '" + loop + "'");
}

}  // namespace

const std::vector<LoopSpec>& loop_specs(bool planar) {
  static const std::vector<LoopSpec> cascade = cascade_loops(), plane = planar_loops();
  return planar ? plane : cascade;
}

const LoopSpec* find_loop(bool planar, const std::string& name) {
  for (const LoopSpec& l : loop_specs(planar)) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

std::string target_names(bool planar) {
  std::string s;
  for (const LoopSpec& l : loop_specs(planar)) {
    if (l.target) s += (s.empty() ? "" : ", ") + l.name;
  }
  return s;
}

int loop_depth(bool planar, const std::string& loop) {
  int depth = 0;
  for (const LoopSpec* l = find_loop(planar, loop); l && !l->inner.empty(); l = find_loop(planar, l->inner)) ++depth;
  return depth;
}

double loop_kp(const TunableGains& gains, const std::string& loop) {
  const Slot s = slot(const_cast<TunableGains&>(gains), loop);
  return s.pid->kp[s.axis];
}

double loop_ki(const TunableGains& gains, const std::string& loop) {
  const Slot s = slot(const_cast<TunableGains&>(gains), loop);
  return s.pid->ki[s.axis];
}

void set_loop_kp(TunableGains& gains, const std::string& loop, double kp) {
  const Slot s = slot(gains, loop);
  s.pid->kp[s.axis] = kp;
  if (s.both_xy) s.pid->kp[1] = kp;
}

std::vector<double> gain_key_values(const TunableGains& gains, const std::string& loop) {
  const Slot s = slot(const_cast<TunableGains&>(gains), loop);
  if (gains.planar) return {s.pid->kp[0]};
  return {s.pid->kp[0], s.pid->kp[1], s.pid->kp[2]};
}

}  // namespace rotorlab
