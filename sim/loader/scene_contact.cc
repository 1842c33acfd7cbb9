#include "sim/loader/scene_contact.h"

#include <cctype>
#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "core/rotations.h"

namespace rotorlab {
namespace {

constexpr double kStartToleranceM = 1e-3;
// The largest contact frequency times step each integrator resolves (>= 12 steps per period for RK4).
double max_omega_h(IntegratorKind kind) { return kind == IntegratorKind::kRk4 ? 0.5 : 0.1; }

void check_name(const YamlSection& s, const std::string& name, const std::vector<ContactShape>& earlier) {
  bool ok = !name.empty();
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) s.fail("name", "'" + name + "'; allowed: letters, digits and _ (it names CSV columns c_NAME_fx ...)");
  for (const ContactShape& e : earlier) {
    if (e.name == name) s.fail("name", "'" + name + "' is used twice (the airframe's are foot1..foot4, motor1..motorN, body); allowed: unique names");
  }
}

ContactShape read_shape(const YamlSection& s, const ContactShape& defaults, const std::vector<ContactShape>& earlier) {
  ContactShape c = defaults;
  const bool capsule = s.choice("shape", {"sphere", "capsule"}, "sphere") == "capsule";
  if (capsule) {
    s.check_keys({"name", "shape", "from_m", "to_m", "radius_m", "stiffness_N_m", "damping_s_m", "rolls"});
    c.kind = ContactShape::Kind::kCapsule;
    c.rolls = s.boolean("rolls", false);
    c.from_m = s.vec3("from_m");
    c.to_m = s.vec3("to_m");
    if (!((c.to_m - c.from_m).norm() > 0.0)) s.fail("to_m", "equals from_m: a capsule needs two different ends (or use shape: sphere)");
  } else {
    s.check_keys({"name", "shape", "position_m", "radius_m", "stiffness_N_m", "damping_s_m"});
    c.from_m = c.to_m = s.vec3("position_m");
  }
  c.name = s.text("name");
  check_name(s, c.name, earlier);
  c.radius_m = s.number("radius_m", c.radius_m);
  if (!(c.radius_m > 0.0)) s.fail("radius_m", "must be > 0 m, got " + format_number(c.radius_m));
  c.stiffness_N_m = s.number("stiffness_N_m", c.stiffness_N_m);
  if (!(c.stiffness_N_m > 0.0)) s.fail("stiffness_N_m", "must be > 0 N/m, got " + format_number(c.stiffness_N_m));
  c.damping_s_m = s.number("damping_s_m", c.damping_s_m);
  if (!(c.damping_s_m >= 0.0)) s.fail("damping_s_m", "must be >= 0 s/m, got " + format_number(c.damping_s_m));
  return c;
}

void check_stiffness(const YamlSection& s, const ContactConfig& c, const Airframe& a, const SimulationConfig& sim) {
  const double omega = contact_frequency_rad_s(contact_points(c.shapes, a.mass_kg), a.mass_kg, a.inertia_kg_m2);
  const double limit = max_omega_h(sim.integrator), h = sim.dynamics_step_s;
  if (omega * h <= limit) return;
  const double factor = (limit / (omega * h)) * (limit / (omega * h));  // omega grows as sqrt(k)
  double k_max = 0.0;
  for (const ContactShape& shape : c.shapes) k_max = std::max(k_max, shape.stiffness_N_m);
  s.fail(s.has("stiffness_N_m") ? "stiffness_N_m" : "",
         "the contact (stiffest shape " + format_number(k_max) + " N/m) rings at " + format_number(omega) +
             " rad/s on mass " + format_number(a.mass_kg) + " kg, too fast for simulation.dynamics_step_s " +
             format_number(h) + " s (" + (sim.integrator == IntegratorKind::kRk4 ? "rk4" : "euler") +
             " needs omega h <= " + format_number(limit) + "); allowed: contact stiffness_N_m <= " +
             format_number(k_max * factor) + " N/m, or simulation.dynamics_step_s <= " + format_number(limit / omega) +
             " s");
}

}  // namespace

ContactConfig read_contact(const YamlSection& root, const Airframe& airframe, const SimulationConfig& simulation) {
  ContactConfig c;
  if (!root.has("contact")) return c;
  const YamlSection s = root.child("contact");
  s.check_keys({"enabled", "airframe_shapes", "stiffness_N_m", "damping_s_m", "stick_speed_m_s", "shapes"});
  c.enabled = s.boolean("enabled", true);
  ContactShape defaults;
  defaults.stiffness_N_m = s.number("stiffness_N_m", defaults.stiffness_N_m);
  if (!(defaults.stiffness_N_m > 0.0)) s.fail("stiffness_N_m", "must be > 0 N/m, got " + format_number(defaults.stiffness_N_m));
  defaults.damping_s_m = s.number("damping_s_m", defaults.damping_s_m);
  if (!(defaults.damping_s_m >= 0.0)) s.fail("damping_s_m", "must be >= 0 s/m, got " + format_number(defaults.damping_s_m));
  c.stick_speed_m_s = s.positive("stick_speed_m_s", c.stick_speed_m_s);
  if (s.boolean("airframe_shapes", true)) c.shapes = airframe_shapes(airframe, defaults);
  if (s.has("shapes")) {
    for (const YamlSection& item : s.items("shapes")) c.shapes.push_back(read_shape(item, defaults, c.shapes));
  }
  if (c.enabled && c.shapes.empty()) s.fail("shapes", "no contact shapes (airframe_shapes: false and no shapes); allowed: airframe_shapes: true or a shapes list");
  if (c.enabled) check_stiffness(s, c, airframe, simulation);
  return c;
}

void check_contact_start(const Scene& scene, const std::string& initial_where) {
  const ContactConfig* contact = find_force_element<ContactConfig>(scene);
  if (!contact) return;
  const Eigen::Matrix3d r = quaternion_from_roll_pitch_yaw(scene.initial.roll_pitch_yaw_rad).toRotationMatrix();
  const std::vector<Surface> surfaces = collision_surfaces(scene.world);
  for (const ContactPoint& p : contact_points(contact->shapes, scene.airframe.mass_kg)) {
    const Eigen::Vector3d centre = scene.initial.position_m + r * p.position_m;
    for (const Surface& s : surfaces) {
      Eigen::Vector3d n;
      const double depth = p.radius_m - s.closest(centre, n);
      if (depth <= kStartToleranceM) continue;
      throw InputError(initial_where + ": contact shape '" + contact->shapes[p.shape].name + "' starts " +
                       format_number(depth) + " m inside " + s.name + "; a vehicle cannot start inside a surface "
                       "with contact on: move it " + format_number(depth) + " m along [" + format_number(n.x()) + ", " +
                       format_number(n.y()) + ", " + format_number(n.z()) + "] (the surface's normal)");
    }
  }
}

}  // namespace rotorlab
