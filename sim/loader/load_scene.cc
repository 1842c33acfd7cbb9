#include "sim/spec/scene.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "core/input_error.h"
#include "core/work_limits.h"
#include "sim/loader/controller_registry.h"
#include "sim/loader/force_element_readers.h"
#include "sim/loader/scene_aero.h"
#include "sim/loader/scene_arm.h"
#include "sim/loader/scene_contact.h"
#include "sim/loader/scene_document.h"
#include "sim/loader/scene_planar.h"
#include "sim/loader/scene_reference.h"
#include "sim/loader/scene_sensing.h"
#include "sim/loader/scene_world.h"
#include "sim/model/mixer.h"
#include "sim/run/simulator.h"

// Scene loader: every section is read through YamlSection so that each message names
// "FILE:LINE: field 'a.b'" and what is allowed. Values are validated here, once, so the blocks
// (mixer, motors, dynamics, controller) can assume a physical airframe and a consistent time grid.
namespace rotorlab {
namespace {

constexpr double kDegToRad = kRadPerDeg;

// Defaults: the AscTec Hummingbird as parameterised in RotorPy (Folk et al. 2023,
// rotorpy/vehicles/hummingbird_params.py). scenes/default.yaml repeats them with the source.
constexpr double kDefaultMassKg = 0.5;
constexpr double kDefaultIxx = 3.65e-3, kDefaultIyy = 3.68e-3, kDefaultIzz = 7.03e-3;  // kg m^2
constexpr double kDefaultArmLengthM = 0.17;
constexpr double kDefaultThrustFactor = 5.57e-6;  // C_T, N/(rad/s)^2
constexpr double kDefaultDragFactor = 1.36e-7;    // C_D, N m/(rad/s)^2
constexpr double kDefaultMinSpeed = 0.0;          // rad/s
constexpr double kDefaultMaxSpeed = 1500.0;       // rad/s
constexpr double kDefaultMotorTau = 0.005;        // s
constexpr double kDefaultGravity = 9.81;          // m/s^2
constexpr double kDefaultPropRadius = 0.10;       // m (RotorPy rotor_radius: 8-inch propellers)

// Optional section: present -> the child, absent -> an empty section that still names the file.
YamlSection section_or_empty(const YamlSection& root, const std::string& key) { return root.member(key); }

// The sections the planar model reads; any other (contact, wind, a controller: it has its own) would be
// accepted and change nothing, so it is refused naming the model.
void check_planar_sections(const YamlSection& root) {
  const std::vector<std::string> read = {"model", "airframe", "reference", "initial", "simulation", "planar",
                                         "world", "render", "panels"};
  for (const auto& kv : root.node()) {
    const std::string key = kv.first.Scalar();
    if (std::find(read.begin(), read.end(), key) != read.end()) continue;
    root.fail(key, "is not simulated by the planar model (model: planar flies its own controller, set in "
                   "planar.mode and planar.gains, with no force elements, wind or arm); allowed with model "
                   "planar: model, airframe, reference, initial, simulation, planar, world, render, panels; "
                   "remove it or use model: multirotor");
  }
}

// yaml-cpp keeps the first of two equal keys in a map, so a student who edits the second copy would
// see nothing change: reject duplicates anywhere in the document (controller and render sections too).
void check_no_duplicate_keys(const YamlSection& s) {
  if (s.node().IsSequence()) {
    for (const YamlSection& item : s.elements()) check_no_duplicate_keys(item);
    return;
  }
  if (!s.node().IsMap()) return;
  std::vector<std::pair<std::string, int>> seen;  // key, 1-based line
  for (const auto& kv : s.node()) {
    if (!kv.first.IsScalar()) {  // YAML allows `? [a, b] : 1`; no scene key is one (found by fuzz_scene)
      throw InputError(s.file() + ":" + std::to_string(kv.first.Mark().line + 1) + ": a key in " +
                       (s.path().empty() ? std::string("the top level") : "field '" + s.path() + "'") +
                       " is a list or a map; allowed: plain names such as mass_kg");
    }
    const std::string key = kv.first.Scalar();
    for (const auto& [earlier, line] : seen) {
      if (earlier == key) {
        s.fail(key, "appears twice (first on line " + std::to_string(line) + "); allowed: each key once");
      }
    }
    seen.emplace_back(key, kv.first.Mark().line + 1);
    check_no_duplicate_keys(YamlSection(kv.second, s.file(), s.path().empty() ? key : s.path() + "." + key));
  }
}

double non_negative(const YamlSection& s, const std::string& key, double fallback) {
  const double value = s.number(key, fallback);
  if (value < 0.0) s.fail(key, "must be >= 0, got " + format_number(value));
  return value;
}

// An angle vector given in radians under `key` or in degrees under `key_deg`, not both (has_angle).
Eigen::Vector3d angles3(const YamlSection& s, const std::string& key, const std::string& key_deg) {
  if (!has_angle(s, key, key_deg)) return Eigen::Vector3d::Zero();
  return s.has(key) ? s.vec3(key) : Eigen::Vector3d(s.vec3(key_deg) * kDegToRad);
}

// ---- airframe ---------------------------------------------------------------------------------

Eigen::Matrix3d read_inertia(const YamlSection& s) {
  return read_inertia_tensor(s, "inertia_kg_m2", Eigen::Vector3d(kDefaultIxx, kDefaultIyy, kDefaultIzz).asDiagonal());
}

Spin read_spin(const YamlSection& s) {
  return s.choice("spin", {"cw", "ccw"}, "") == "cw" ? Spin::kCW : Spin::kCCW;
}

// Custom rotor list: {position_m, axis, spin, thrust_factor, drag_factor, propeller_radius_m}.
std::vector<Rotor> read_custom_rotors(const YamlSection& airframe, const RotorDefaults& d) {
  if (!airframe.has("rotors")) airframe.fail("rotors", "is required with preset 'custom' (a list of rotors)");
  const std::vector<YamlSection> items = airframe.items("rotors");
  if (items.size() > static_cast<size_t>(kMaxRotors)) {
    // Checked before anything is sized by the count (the hot path's vectors have a fixed capacity).
    airframe.fail("rotors", "has " + std::to_string(items.size()) + " rotors; allowed 1 to " +
                                std::to_string(kMaxRotors));
  }
  std::vector<Rotor> rotors;
  for (const YamlSection& r : items) {
    r.check_keys({"position_m", "axis", "spin", "thrust_factor", "drag_factor", "propeller_radius_m"});
    if (!r.has("spin")) r.fail("spin", "is required; allowed: cw, ccw (seen from above)");
    Rotor rotor;
    rotor.position_m = r.vec3("position_m");
    const Eigen::Vector3d axis = r.vec3("axis", Eigen::Vector3d::UnitZ());
    if (!(axis.norm() > 1e-9)) r.fail("axis", "must not be zero; allowed: any non-zero direction (normalised)");
    rotor.axis = axis.normalized();
    rotor.spin = read_spin(r);
    rotor.thrust_factor_N_s2 = r.positive("thrust_factor", d.thrust_factor_N_s2);
    rotor.drag_factor_N_m_s2 = non_negative(r, "drag_factor", d.drag_factor_N_m_s2);
    rotor.propeller_radius_m = r.positive("propeller_radius_m", d.propeller_radius_m);
    rotor.min_speed_rad_s = d.min_speed_rad_s;
    rotor.max_speed_rad_s = d.max_speed_rad_s;
    rotors.push_back(rotor);
  }
  if (rotors.empty()) airframe.fail("rotors", "needs at least 1 rotor");
  return rotors;
}

RotorDefaults read_rotor_defaults(const YamlSection& s) {
  RotorDefaults d;
  d.thrust_factor_N_s2 = s.positive("thrust_factor", kDefaultThrustFactor);
  d.drag_factor_N_m_s2 = non_negative(s, "drag_factor", kDefaultDragFactor);
  d.min_speed_rad_s = non_negative(s, "min_speed_rad_s", kDefaultMinSpeed);
  d.max_speed_rad_s = s.positive("max_speed_rad_s", kDefaultMaxSpeed);
  d.propeller_radius_m = s.positive("propeller_radius_m", kDefaultPropRadius);
  if (d.min_speed_rad_s > d.max_speed_rad_s) {
    s.fail("min_speed_rad_s", "(" + format_number(d.min_speed_rad_s) + " rad/s) is above max_speed_rad_s (" +
                                  format_number(d.max_speed_rad_s) + " rad/s); allowed: 0 <= min <= max");
  }
  return d;
}

// The airframe must be able to hover: w_hover = sqrt(m g / sum_i C_T,i axis_z,i) within [min, max].
void check_hover(const YamlSection& s, const Airframe& a) {
  const double lift_per_w2 = lift_factor_N_s2(a.rotors);  // N/(rad/s)^2 upward at equal rotor speeds
  if (!(lift_per_w2 > 0.0)) {
    s.fail("rotors", "the rotors give no upward thrust (sum of C_T * axis_z is " + format_number(lift_per_w2) +
                         "); allowed: axes with a positive z component");
  }
  const double hover = hover_speed_rad_s(a);
  const double max_speed = a.rotors.front().max_speed_rad_s;
  const double min_speed = a.rotors.front().min_speed_rad_s;
  const std::string formula = " (sqrt(m g / sum C_T axis_z) = sqrt(" + format_number(a.mass_kg) + " * " +
                              format_number(a.gravity_m_s2) + " / " + format_number(lift_per_w2) + "))";
  if (max_speed < hover) {
    s.fail("max_speed_rad_s", format_number(max_speed) + " rad/s is below the hover speed " + format_number(hover) + " rad/s" +
                                  formula + "; allowed: max_speed_rad_s > " + format_number(hover));
  }
  if (min_speed > hover) {
    s.fail("min_speed_rad_s", format_number(min_speed) + " rad/s is above the hover speed " + format_number(hover) + " rad/s" +
                                  formula + "; allowed: min_speed_rad_s < " + format_number(hover));
  }
}

// payloads: [{name, mass_kg, position_m, inertia_kg_m2 [Ixx, Iyy, Izz] about its own CoG, body axes}]
// (a tool, a tank): added to the airframe's mass, and to its inertia about the body origin by the
// parallel-axis theorem, J += J_i + m_i (|p_i|^2 I - p_i p_i^T). Their first moment must balance
// (|sum m_i p_i| / m_total <= 1 mm): the body origin stays the CoG, as the rigid body and mixer assume.
void add_payloads(const YamlSection& s, Airframe& a) {
  if (!s.has("payloads")) return;
  Eigen::Vector3d moment_kg_m = Eigen::Vector3d::Zero();
  for (const YamlSection& p : s.items("payloads")) {
    p.check_keys({"name", "mass_kg", "position_m", "inertia_kg_m2"});
    p.text("name");
    const double m = p.positive("mass_kg", 1.0);
    const Eigen::Vector3d r = p.vec3("position_m", Eigen::Vector3d::Zero());
    const Eigen::Vector3d own = p.vec3("inertia_kg_m2", Eigen::Vector3d::Zero());
    if (own.minCoeff() < 0.0) p.fail("inertia_kg_m2", "moments must be >= 0 kg m^2 ([Ixx, Iyy, Izz] about its own CoG)");
    a.inertia_kg_m2 += Eigen::Matrix3d(own.asDiagonal()) + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    a.mass_kg += m;
    moment_kg_m += m * r;
  }
  const Eigen::Vector3d cog_m = moment_kg_m / a.mass_kg;
  if (cog_m.norm() > 1e-3) {
    s.fail("payloads", "move the body's CoG to [" + format_number(cog_m.x()) + ", " + format_number(cog_m.y()) + ", " +
                           format_number(cog_m.z()) + "] m; allowed: payloads that balance (sum of mass_kg * position_m "
                           "within 1 mm of the body origin times the total mass)");
  }
}

Airframe read_airframe(const YamlSection& s) {
  s.check_keys({"preset", "mass_kg", "inertia_kg_m2", "arm_length_m", "thrust_factor", "drag_factor",
                "min_speed_rad_s", "max_speed_rad_s", "motor_time_constant_s", "gravity_m_s2", "rotors",
                "propeller_radius_m", "payloads"});
  std::vector<std::string> presets = preset_names();
  presets.push_back("custom");
  Airframe a;
  a.name = s.choice("preset", presets, "quad_x");
  a.mass_kg = s.number("mass_kg", kDefaultMassKg);
  if (!(a.mass_kg > 0.0)) s.fail("mass_kg", "must be > 0 kg, got " + format_number(a.mass_kg));
  a.inertia_kg_m2 = read_inertia(s);
  a.arm_length_m = s.positive("arm_length_m", kDefaultArmLengthM);
  a.motor_time_constant_s = non_negative(s, "motor_time_constant_s", kDefaultMotorTau);
  a.gravity_m_s2 = non_negative(s, "gravity_m_s2", kDefaultGravity);
  const RotorDefaults defaults = read_rotor_defaults(s);
  if (a.name == "custom") {
    a.rotors = read_custom_rotors(s, defaults);
  } else {
    if (s.has("rotors")) s.fail("rotors", "is only allowed with preset 'custom' (preset is '" + a.name + "')");
    a.rotors = preset_rotors(a.name, a.arm_length_m, defaults);
  }
  add_payloads(s, a);
  check_hover(s, a);
  return a;
}

// ---- initial state, simulation (the reference: scene_reference.cc) --------------------------

InitialState read_initial(const YamlSection& s, const Airframe& airframe) {
  s.check_keys({"position", "velocity", "roll_pitch_yaw", "roll_pitch_yaw_deg", "body_rates", "rotor_speeds"});
  InitialState init;
  init.position_m = s.vec3("position", Eigen::Vector3d::Zero());
  init.velocity_m_s = s.vec3("velocity", Eigen::Vector3d::Zero());
  init.roll_pitch_yaw_rad = angles3(s, "roll_pitch_yaw", "roll_pitch_yaw_deg");
  init.body_rates_rad_s = s.vec3("body_rates", Eigen::Vector3d::Zero());
  if (s.has("rotor_speeds")) {
    init.rotor_speeds_rad_s = s.numbers("rotor_speeds");
    const size_t n = airframe.rotors.size();
    if (init.rotor_speeds_rad_s.size() != n) {
      s.fail("rotor_speeds", "has " + std::to_string(init.rotor_speeds_rad_s.size()) +
                                 " values; allowed: one per rotor (" + std::to_string(n) + ") in rad/s");
    }
    for (size_t i = 0; i < n; ++i) {
      const Rotor& r = airframe.rotors[i];
      const double w = init.rotor_speeds_rad_s[i];
      if (w < r.min_speed_rad_s || w > r.max_speed_rad_s) {
        s.fail("rotor_speeds", "w" + std::to_string(i + 1) + " = " + format_number(w) + " rad/s is outside [" +
                                   format_number(r.min_speed_rad_s) + ", " + format_number(r.max_speed_rad_s) + "] rad/s");
      }
    }
  }
  return init;
}

SimulationConfig read_simulation(const YamlSection& s) {
  s.check_keys({"duration_s", "dynamics_step_s", "controller_period_s", "log_rate_hz", "log_period_s",
                "integrator"});
  SimulationConfig c;
  c.duration_s = s.positive("duration_s", c.duration_s);
  c.dynamics_step_s = s.positive("dynamics_step_s", c.dynamics_step_s);
  c.controller_period_s = s.positive("controller_period_s", c.dynamics_step_s);
  if (c.dynamics_step_s > c.duration_s) {
    s.fail("dynamics_step_s", format_number(c.dynamics_step_s) + " s is longer than duration_s " + format_number(c.duration_s) +
                                  " s; allowed: dynamics_step_s <= duration_s");
  }
  // The controller ticks every k-th dynamics step and holds its output in between.
  const double ratio = c.controller_period_s / c.dynamics_step_s;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    s.fail("controller_period_s", format_number(c.controller_period_s) + " s; allowed: a whole multiple (1, 2, ...) of "
                                      "dynamics_step_s (" + format_number(c.dynamics_step_s) + " s)");
  }
  if (s.has("log_rate_hz") && s.has("log_period_s")) {
    s.fail("log_period_s", "give either log_rate_hz or log_period_s, not both");
  }
  if (s.has("log_rate_hz")) c.log_period_s = 1.0 / s.positive("log_rate_hz", 100.0);
  c.log_period_s = non_negative(s, "log_period_s", c.log_period_s);
  c.integrator = s.choice("integrator", {"rk4", "euler"}, "rk4") == "rk4" ? IntegratorKind::kRk4
                                                                          : IntegratorKind::kEuler;
  // Bounded work, refused before anything runs: the steps named at dynamics_step_s, the rows at the log key.
  check_work(s.where("dynamics_step_s"), c.duration_s / c.dynamics_step_s, work_limits().max_dynamics_steps,
             "dynamics steps (duration_s / dynamics_step_s)");
  const char* log_key = s.has("log_rate_hz") ? "log_rate_hz" : s.has("log_period_s") ? "log_period_s" : "duration_s";
  c.log_rows_where = s.where(log_key);
  step_grid(c, c.log_rows_where);
  return c;
}

// Default airframe for scenes without an airframe section (planar scenes draw it in the renderer).
// Radius of the sphere around the CoG that holds every rotor disc [m].
double vehicle_radius_m(const Airframe& a) {
  double r = 0.0;
  for (const Rotor& rotor : a.rotors) r = std::max(r, rotor.position_m.norm() + rotor.propeller_radius_m);
  return r;
}

Airframe default_airframe(const std::string& file) {
  return read_airframe(YamlSection(YAML::Node(), file, "airframe"));
}

}  // namespace

// inertia tensor under `key`: [Ixx, Iyy, Izz] (principal axes = body axes) or a full 3x3 list of lists,
// symmetric positive definite with principal moments that satisfy the triangle inequality.
Eigen::Matrix3d read_inertia_tensor(const YamlSection& s, const std::string& key, const Eigen::Matrix3d& fallback) {
  if (!s.has(key)) return fallback;
  const YamlSection m = s.child(key);
  const std::string allowed = "expected [Ixx, Iyy, Izz] or a 3x3 list of lists [[Ixx, Ixy, Ixz], [..], [..]] in kg m^2";
  if (!m.node().IsSequence() || m.node().size() == 0) s.fail(key, allowed);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  if (!m.node()[0].IsSequence()) {
    const std::vector<double> d = s.numbers(key);
    if (d.size() != 3) s.fail(key, allowed + ", got " + std::to_string(d.size()) + " numbers");
    inertia = Eigen::Vector3d(d[0], d[1], d[2]).asDiagonal();
  } else {
    if (m.node().size() != 3) s.fail(key, allowed);
    for (int i = 0; i < 3; ++i) {
      const YAML::Node row = m.node()[static_cast<size_t>(i)];
      if (!row.IsSequence() || row.size() != 3) s.fail(key, allowed);
      for (int j = 0; j < 3; ++j) {
        double v = 0.0;
        const YAML::Node cell = row[static_cast<size_t>(j)];
        if (!cell.IsScalar() || !YAML::convert<double>::decode(cell, v) || !std::isfinite(v)) {
          s.fail(key, allowed + "; row " + std::to_string(i + 1) + " has a non-number");
        }
        inertia(i, j) = v;
      }
    }
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    s.fail(key, "must be symmetric (Ixy = Iyx, ...); allowed: a symmetric positive definite matrix");
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (!(moments.minCoeff() > 0.0)) {
    s.fail(key, "is not positive definite (smallest principal moment " + format_number(moments.minCoeff()) +
                    " kg m^2); allowed: a symmetric positive definite matrix (all Ixx, Iyy, Izz > 0)");
  }
  // Any rigid body has I1 + I2 >= I3 for its principal moments (I3 = integral of x^2 + y^2, and
  // I1 + I2 adds 2 z^2 to it); a violation is a typo, not a vehicle. Sorted ascending by Eigen.
  if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
    s.fail(key, "principal moments " + format_number(moments[0]) + ", " + format_number(moments[1]) + ", " + format_number(moments[2]) +
                    " kg m^2 are not those of a rigid body; allowed: each moment <= the sum of the other two");
  }
  return inertia;
}

std::vector<std::string> scene_sections() {
  std::vector<std::string> sections = {"model", "airframe", "controller", "reference", "initial", "simulation",
                                       "planar", "world", "wind", "arm", "render", "panels", "sensors", "estimator"};
  for (const std::string& s : force_element_sections()) sections.push_back(s);
  return sections;
}

namespace {

Scene load_scene_document(const YamlSection& root, const std::string& path) {
  // A file with only comments is an empty map: every default (Hummingbird hovering at the origin).
  const std::vector<std::string> sections = scene_sections();
  if (!root.node().IsMap() && !root.node().IsNull()) {
    std::string list;
    for (const std::string& s : sections) list += (list.empty() ? "" : ", ") + s;
    throw InputError(path + ":1: the scene must be a map of sections (" + list + ")");
  }
  check_no_duplicate_keys(root);
  root.check_keys(sections);
  Scene scene;
  scene.file = path;
  scene.document = std::make_shared<const SceneDocument>(SceneDocument{root});
  scene.model = root.choice("model", {"multirotor", "planar"}, "multirotor") == "planar" ? ModelKind::kPlanar
                                                                                        : ModelKind::kMultirotor;
  if (scene.model == ModelKind::kMultirotor && root.has("planar")) {
    root.fail("planar", "is only read with 'model: planar' (this scene's model is multirotor)");
  }
  if (scene.model == ModelKind::kPlanar) check_planar_sections(root);
  scene.airframe = root.has("airframe") ? read_airframe(root.child("airframe")) : default_airframe(path);
  scene.simulation = read_simulation(section_or_empty(root, "simulation"));
  const std::string dir = std::filesystem::path(path).parent_path().string();
  scene.world = read_world(root, dir.empty() ? "." : dir);
  read_force_elements(root, scene);
  scene.initial = read_initial(section_or_empty(root, "initial"), scene.airframe);
  const ContactConfig* contact = find_force_element<ContactConfig>(scene);
  if (contact && scene.world.ground.enabled && !section_or_empty(root, "initial").has("position")) {
    // Without a start position a vehicle with contact stands on the ground under the origin.
    scene.initial.position_m = standing_position_m(*contact, scene.world, scene.initial.roll_pitch_yaw_rad);
  }
  scene.reference = read_reference(section_or_empty(root, "reference"), scene.initial);
  if (scene.model == ModelKind::kPlanar) scene.planar = read_planar(section_or_empty(root, "planar"), scene.airframe);
  const AerodynamicsConfig* aerodynamics = find_force_element<AerodynamicsConfig>(scene);
  scene.wind = read_wind(root, aerodynamics ? *aerodynamics : AerodynamicsConfig{});
  scene.arm = read_arm(root, scene.airframe, scene.simulation, dir.empty() ? "." : dir);
  const YamlSection initial = section_or_empty(root, "initial");
  const std::string initial_where =
      initial.has("position") ? initial.where("position")
                              : path + ":1: the default start [" + format_number(scene.initial.position_m.x()) + ", " +
                                    format_number(scene.initial.position_m.y()) + ", " +
                                    format_number(scene.initial.position_m.z()) + "] (no initial.position)";
  // With contact on, the shapes decide what may touch (a landed vehicle sits on the floor or a box);
  // without it, nothing may be within the vehicle's radius.
  if (contact) {
    check_contact_start(scene, initial_where);
  } else {
    check_clear_of_obstacles(scene.world, scene.initial.position_m, vehicle_radius_m(scene.airframe), initial_where);
  }
  scene.sensing = read_sensing(root, scene.simulation, scene.airframe.gravity_m_s2);
  // Last: a controller's reader may check the section against the airframe (rank of H, rotor count).
  scene.controller = read_controller(section_or_empty(root, "controller"), scene);
  // A planar scene flies its own controller (no controller section is allowed): say which.
  if (scene.model == ModelKind::kPlanar) scene.controller.type = planar_controller_type(scene.planar.mode);
  check_attitude_setpoints(section_or_empty(root, "reference"), scene);
  // Every key above was asked for by its reader; one that none asked for changes nothing and is refused.
  // render: and panels: belong to render/ and plot/, which check theirs when they read them.
  root.check_every_key_read({"render", "panels"});
  return scene;
}

}  // namespace

Scene load_scene(const std::string& path) { return load_scene_document(load_yaml_file(path), path); }

Scene load_scene_text(const std::string& text, const std::string& path) {
  return load_scene_document(parse_yaml_text(text, path), path);
}


YamlSection scene_root(const Scene& scene) {
  if (scene.document) return scene.document->root;
  return YamlSection(YAML::Node(YAML::NodeType::Map), scene.file, "");
}

}  // namespace rotorlab
