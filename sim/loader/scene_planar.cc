#include "sim/loader/scene_planar.h"

#include <algorithm>
#include <vector>

#include "core/angles.h"
#include "core/yaml/yaml_fields.h"
#include "sim/loader/scene_pid.h"
#include "sim/model/airframe.h"

namespace rotorlab {
namespace {

// Outer loops (angle, position, height) have a derivative term; the inner rate loops have none.
constexpr PidSectionShape kOuterLoop{1, true, false};
constexpr PidSectionShape kInnerLoop{1, false, false};

PlanarGains parse_gains(const YamlSection& planar) {
  PlanarGains g;
  if (!planar.has("gains")) return g;
  const YamlSection s = planar.child("gains");
  s.check_keys({"pitch", "pitch_rate", "x", "vx", "height", "vz", "max_pitch_rad", "max_speed_m_s"});
  g.pitch = read_pid_gains(s, "pitch", g.pitch, kOuterLoop);
  g.pitch_rate = read_pid_gains(s, "pitch_rate", g.pitch_rate, kInnerLoop);
  g.x = read_pid_gains(s, "x", g.x, kOuterLoop);
  g.vx = read_pid_gains(s, "vx", g.vx, kInnerLoop);
  g.height = read_pid_gains(s, "height", g.height, kOuterLoop);
  g.vz = read_pid_gains(s, "vz", g.vz, kInnerLoop);
  g.max_pitch_rad = s.positive("max_pitch_rad", g.max_pitch_rad);
  if (g.max_pitch_rad >= 1.4) s.fail("max_pitch_rad", "must be below 1.4 rad (80 degrees)");
  g.max_speed_m_s = s.positive("max_speed_m_s", g.max_speed_m_s);
  return g;
}

// The mode names in PlanarMode's order.
const std::vector<std::string> kModeNames = {"open_loop", "pitch", "position", "height", "full"};

PlanarMode parse_mode(const YamlSection& planar) {
  const std::string m = planar.choice("mode", kModeNames, "open_loop");
  return static_cast<PlanarMode>(std::find(kModeNames.begin(), kModeNames.end(), m) - kModeNames.begin());
}

}  // namespace

std::string planar_controller_type(PlanarMode mode) { return "planar_" + kModeNames.at(static_cast<size_t>(mode)); }

PlanarSetup read_planar(const YamlSection& p, const Airframe& a) {
  p.check_keys({"mass_kg", "inertia_yy_kg_m2", "gravity_m_s2", "mode", "inputs", "pitch_reference",
                "pitch_interpolation", "gains"});
  PlanarSetup setup;
  setup.parameters.mass_kg = p.positive("mass_kg", a.mass_kg > 0.0 ? a.mass_kg : 0.5);
  setup.parameters.inertia_yy_kg_m2 =
      p.positive("inertia_yy_kg_m2", a.inertia_kg_m2(1, 1) > 0.0 ? a.inertia_kg_m2(1, 1) : 3.68e-3);
  setup.parameters.gravity_m_s2 = p.positive("gravity_m_s2", a.gravity_m_s2 > 0.0 ? a.gravity_m_s2 : 9.81);
  setup.mode = parse_mode(p);
  setup.gains = parse_gains(p);
  const double hover_N = setup.parameters.mass_kg * setup.parameters.gravity_m_s2;
  if (p.has("inputs")) {
    for (const YamlSection& e : p.items("inputs")) {
      e.check_keys({"t", "thrust", "torque"});
      PlanarSetup::Input in{e.number("t"), PlanarInput{e.number("thrust", hover_N), e.number("torque", 0.0)}};
      if (in.u.thrust_N < 0.0) e.fail("thrust", "must be >= 0 N (rotors only push)");
      if (!setup.inputs.empty() && !(in.t_s > setup.inputs.back().t_s)) e.fail("t", "times must increase");
      setup.inputs.push_back(in);
    }
  }
  if (setup.mode == PlanarMode::kOpenLoop && setup.inputs.empty()) {
    p.fail("inputs", "mode open_loop needs a list of inputs {t, thrust, torque}");
  }
  if (setup.mode != PlanarMode::kOpenLoop && p.has("inputs")) {
    p.fail("inputs", "is only read in mode open_loop");
  }
  setup.pitch_linear = p.choice("pitch_interpolation", {"step", "linear"}, "step") == "linear";
  if (p.has("pitch_reference")) {
    for (const YamlSection& e : p.items("pitch_reference")) {
      e.check_keys({"t", "theta", "theta_deg"});
      if (e.has("theta") == e.has("theta_deg")) e.fail("", "give one of theta [rad] or theta_deg");
      const double theta = e.has("theta") ? e.number("theta") : e.number("theta_deg") * kRadPerDeg;
      if (!setup.pitch_reference.empty() && !(e.number("t") > setup.pitch_reference.back().t_s)) {
        e.fail("t", "times must increase");
      }
      setup.pitch_reference.push_back({e.number("t"), theta});
    }
  }
  return setup;
}

}  // namespace rotorlab
