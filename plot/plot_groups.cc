#include "plot/plot_groups.h"

#include "core/angles.h"
#include "plot/axis_min_span.h"
#include "plot/plot_text.h"
#include "trajectory/trajectory_contract.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorlab {
namespace {

struct ColumnSpec {
  std::string column;
  std::string label;
  int color;
  LineKind kind;
};

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

// Yaw is logged wrapped to (-pi, pi]; drawn as is, a turn through 180 deg becomes a vertical line across the
// figure. Undo each jump of more than pi between samples (as MATLAB's unwrap), so the curve stays continuous.
std::vector<double> unwrapped_rad(const std::vector<double>& v) {
  std::vector<double> out(v);
  double offset = 0.0;
  for (size_t i = 1; i < out.size(); ++i) {
    const double jump = v[i] - v[i - 1];
    if (jump > kPi) offset -= 2.0 * kPi;
    if (jump < -kPi) offset += 2.0 * kPi;
    out[i] = v[i] + offset;
  }
  return out;
}

// What a column holds comes from the table's schema (what the writer declared, or the trajectory contract),
// not from its name here: angles (wrapped, in rad) are unwrapped and shown in degrees, angular rates in
// deg/s, everything else in its own unit.
std::vector<double> display_values(const Channel& channel, const std::vector<double>& values) {
  if (channel.kind == ChannelKind::kAngle) return scaled(unwrapped_rad(values), kDegPerRad);
  if (channel.kind == ChannelKind::kRate) return scaled(values, kDegPerRad);
  return values;
}

std::string display_unit(const Channel& channel) {
  if (channel.kind == ChannelKind::kAngle) return "deg";
  if (channel.kind == ChannelKind::kRate) return "deg/s";
  if (channel.unit == "N m") return "N\u00b7m";
  return channel.unit;
}

// A dashed reference (or command) equal to its state at every sample says nothing the state does not: a run
// logs exactly that where nothing is commanded (a planar mode's free axis, an open-loop run, commands of a
// model without motors). It is left out, and with it the legend's entry, so a legend lists only what tells
// something.
bool repeats_its_state(const Series& dashed, const std::vector<Series>& drawn) {
  const auto state = std::find_if(drawn.begin(), drawn.end(), [&](const Series& s) {
    return s.kind == LineKind::kSolid && s.color == dashed.color;
  });
  if (state == drawn.end() || state->y.size() != dashed.y.size()) return false;
  for (size_t i = 0; i < dashed.y.size(); ++i) {
    if (std::fabs(dashed.y[i] - state->y[i]) > 1e-9 * (1.0 + std::fabs(state->y[i]))) return false;
  }
  return true;
}

// `data.y_label` is the quantity ("position"); the unit in brackets is the drawn columns' display unit when
// they share one, so an axis never names a unit its values are not in (a column without a declared unit
// gets none). The axis spans at least the unit's min_axis_span, so a quantity that stays put is drawn flat.
GroupResult from_specs(const TrajectoryTable& table, ScopeData data, const std::vector<ColumnSpec>& specs) {
  std::string wanted;
  bool any_state = false;
  std::optional<std::string> unit;
  for (const ColumnSpec& c : specs) {
    if (c.kind == LineKind::kSolid) wanted += (wanted.empty() ? "" : ", ") + c.column;
    const std::optional<size_t> index = table.index(c.column);
    if (!index) continue;
    const Channel& channel = table.channel(*index);
    if (c.kind == LineKind::kSolid) {
      any_state = true;
      const std::string u = plplot_literal(display_unit(channel));
      unit = !unit || *unit == u ? u : std::string();
      data.flat_span = std::max(data.flat_span, min_axis_span(display_unit(channel), data.flat_span));
    }
    Series series{plplot_literal(c.label), display_values(channel, table.column(*index)), c.color, c.kind};
    if (c.kind == LineKind::kDashed && repeats_its_state(series, data.series)) continue;
    data.series.push_back(std::move(series));
  }
  if (unit && !unit->empty()) data.y_label += " [" + *unit + "]";
  GroupResult r;
  if (!table.has("t")) {
    r.skipped_reason = "no column t";
  } else if (!any_state) {
    r.skipped_reason = "no column " + wanted;
  } else {
    data.t_s = table.column("t");
    r.data = std::move(data);
  }
  return r;
}

// Three axes with optional dashed references "<col>_ref" in the same colour.
std::vector<ColumnSpec> triple(const std::vector<std::string>& cols, const std::vector<std::string>& labels,
                               bool with_refs) {
  std::vector<ColumnSpec> specs;
  for (size_t i = 0; i < cols.size(); ++i) {
    specs.push_back({cols[i], labels[i], static_cast<int>(i), LineKind::kSolid});
    if (with_refs) specs.push_back({cols[i] + "_ref", "", static_cast<int>(i), LineKind::kDashed});
  }
  return specs;
}

// A saturation limit is drawn only when some speed (real or commanded) comes within this share of the
// rotor's speed range of it: a limit far from the data would stretch the axis and flatten the curves.
constexpr double kLimitNearShare = 0.05;

void add_reached_limits(const RotorLimits& limits, ScopeData* d) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : d->series) {
    for (double v : s.y) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const double min_rad_s = limits.min_rad_s.value_or(0.0);
  const double span_rad_s = limits.max_rad_s ? *limits.max_rad_s - min_rad_s : min_rad_s;
  const double near_rad_s = kLimitNearShare * span_rad_s;
  if (min_rad_s > 0 && lo <= min_rad_s + near_rad_s) d->limits.push_back({"limits", min_rad_s});
  if (limits.max_rad_s && hi >= *limits.max_rad_s - near_rad_s) d->limits.push_back({"limits", *limits.max_rad_s});
}

GroupResult rotors(const TrajectoryTable& table, const RotorLimits& limits) {
  // Real speeds w1..wN solid, commands w1_cmd..wN_cmd dashed in the same colour.
  std::vector<ColumnSpec> specs;
  for (const std::string& c : table.columns()) {
    const std::optional<int> number = numbered_column(c, "w", "");
    if (!number) continue;
    const int i = *number - 1;
    specs.push_back({c, c, i, LineKind::kSolid});
    specs.push_back({c + "_cmd", "", i, LineKind::kDashed});
  }
  ScopeData d{"rotors", "Rotor speeds", "speed", {}, {}, {}, "commanded"};
  GroupResult r = from_specs(table, d, specs);
  if (specs.empty()) r.skipped_reason = "no rotor speed columns w1..wN";
  if (r.data) add_reached_limits(limits, &*r.data);
  return r;
}

// x - x_ref, y - y_ref, z - z_ref, drawn for runs with wind (a disturbance is what makes the tracking error
// the figure to look at): without wind columns the group is skipped, so the other runs' sheets stay as they were.
GroupResult position_error(const TrajectoryTable& table) {
  GroupResult r;
  if (!table.has("wind_x")) {
    r.skipped_reason = "drawn for runs with wind (no column wind_x)";
    return r;
  }
  ScopeData d{"position_error", "Position error", "error [m]", {}, {}, {}, ""};
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::string state = axes[i], ref = state + "_ref";
    if (!table.has(state) || !table.has(ref)) continue;
    std::vector<double> e = table.column(state);
    const std::vector<double>& target = table.column(ref);
    for (size_t k = 0; k < e.size(); ++k) e[k] -= target[k];
    d.series.push_back({"e_" + state, e, i, LineKind::kSolid});
  }
  if (d.series.empty() || !table.has("t")) {
    r.skipped_reason = "no columns x, x_ref (y, z)";
    return r;
  }
  d.t_s = table.column("t");
  r.data = std::move(d);
  return r;
}

// Every column PREFIX<something>SUFFIX (something non-empty; digits only when `numbered`), solid, in table
// order (plain string matching: std::regex trips GCC 12's -Wmaybe-uninitialized under sanitizers).
std::vector<ColumnSpec> matching(const TrajectoryTable& table, const std::string& prefix, const std::string& suffix,
                                 bool numbered) {
  std::vector<ColumnSpec> specs;
  for (const std::string& c : table.columns()) {
    const bool framed = c.size() > prefix.size() + suffix.size() && c.compare(0, prefix.size(), prefix) == 0 &&
                        c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (!framed || (numbered && !numbered_column(c, prefix, suffix))) continue;
    specs.push_back({c, c, static_cast<int>(specs.size()), LineKind::kSolid});
  }
  return specs;
}

// The arm's joints, named by their reference columns q_<joint>_ref (sim/run/arm_channels.h), in table order.
std::vector<std::string> arm_joint_names(const TrajectoryTable& table) {
  std::vector<std::string> joints;
  for (const ColumnSpec& c : matching(table, "q_", "_ref", false)) {
    const std::string joint = c.column.substr(2, c.column.size() - 2 - 4);
    if (table.has("q_" + joint)) joints.push_back(joint);
  }
  return joints;
}

// q_<joint> solid against q_<joint>_ref dashed in the same colour (degrees), or the joint torques tau_<joint>.
GroupResult arm_group(const std::string& name, const TrajectoryTable& table) {
  const bool angles = name == "arm_joints";
  std::vector<ColumnSpec> specs;
  const std::vector<std::string> joints = arm_joint_names(table);
  for (size_t i = 0; i < joints.size(); ++i) {
    const int color = static_cast<int>(i);
    if (angles) {
      specs.push_back({"q_" + joints[i], joints[i], color, LineKind::kSolid});
      specs.push_back({"q_" + joints[i] + "_ref", "", color, LineKind::kDashed});
    } else {
      specs.push_back({"tau_" + joints[i], joints[i], color, LineKind::kSolid});
    }
  }
  GroupResult r = angles ? from_specs(table, {name, "Arm joint angles", "angle", {}, {}, {}, "reference"}, specs)
                         : from_specs(table, {name, "Arm joint torques", "torque", {}, {}, {}, ""}, specs);
  if (joints.empty()) r.skipped_reason = "no arm joint columns q_NAME, q_NAME_ref";
  return r;
}

GroupResult position_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"position", "Position", "position", {}, {}, {}, "reference"},
                    triple({"x", "y", "z"}, {"x", "y", "z"}, true));
}

// Roll and pitch without yaw: a heading that turns through 250 deg would flatten a few degrees of tilt
// into lines on a shared axis. Yaw has its own group.
GroupResult attitude_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"attitude", "Attitude: roll, pitch (ZYX Euler)", "tilt", {}, {}, {}, "desired"},
                    triple({"roll", "pitch"}, {"roll", "pitch"}, true));
}

GroupResult yaw_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"yaw", "Heading (yaw)", "yaw", {}, {}, {}, "reference"},
                    {{"yaw", "yaw", 0, LineKind::kSolid}, {"yaw_ref", "", 0, LineKind::kDashed}});
}

// The height alone, for lessons about the last centimetres above a surface (ground effect, landing).
GroupResult height_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"height", "Height", "height", {}, {}, {}, "reference"},
                    {{"z", "z", 0, LineKind::kSolid}, {"z_ref", "", 0, LineKind::kDashed}});
}

// A controller's own logged channels (schema group "controller": Controller::extra_channels()), those in
// the unit of the first one, so they share an axis (pd_hover's desired roll and pitch, in degrees).
GroupResult controller_group(const TrajectoryTable& table, const RotorLimits&) {
  std::vector<ColumnSpec> specs;
  std::optional<std::string> unit;
  for (size_t i = 0; i < table.columns().size(); ++i) {
    const Channel& c = table.channel(i);
    if (c.group != "controller" || (unit && display_unit(c) != *unit)) continue;
    unit = display_unit(c);
    specs.push_back({c.name, c.name, static_cast<int>(specs.size()), LineKind::kSolid});
  }
  GroupResult r = from_specs(table, {"controller", "Controller signals", "signal", {}, {}, {}, ""}, specs);
  if (specs.empty()) r.skipped_reason = "no controller channels (schema group 'controller')";
  return r;
}

GroupResult velocity_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"velocity", "Velocity (world)", "velocity", {}, {}, {}, ""},
                    triple({"vx", "vy", "vz"}, {"vx", "vy", "vz"}, false));
}

GroupResult rates_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"rates", "Body rates", "rate", {}, {}, {}, ""},
                    triple({"p", "q", "r"}, {"p", "q", "r"}, false));
}

GroupResult rotors_group(const TrajectoryTable& table, const RotorLimits& limits) { return rotors(table, limits); }

GroupResult thrust_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"thrust", "Total thrust", "thrust", {}, {}, {}, ""},
                    {{"thrust", "thrust", 0, LineKind::kSolid}});
}

GroupResult torques_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"torques", "Torques (body)", "torque", {}, {}, {}, ""},
                    triple({"tau_x", "tau_y", "tau_z"}, {"tau_x", "tau_y", "tau_z"}, false));
}

GroupResult planar_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"planar", "Planar pitch", "pitch", {}, {}, {}, "reference"},
                    triple({"theta"}, {"theta"}, true));
}

GroupResult wind_group(const TrajectoryTable& table, const RotorLimits&) {
  return from_specs(table, {"wind", "Wind (world)", "wind", {}, {}, {}, ""},
                    triple({"wind_x", "wind_y", "wind_z"}, {"wind_x", "wind_y", "wind_z"}, false));
}

GroupResult position_error_group(const TrajectoryTable& table, const RotorLimits&) { return position_error(table); }

// The estimator's attitude error (estimate - truth, yaw wrapped to +-180 deg) and, dashed in the same
// colour, the EKF's +-3 sigma band where logged: an honest filter keeps the error inside its band.
GroupResult estimate_error_group(const TrajectoryTable& table, const RotorLimits&) {
  GroupResult r;
  ScopeData d{"estimate_error", "Attitude estimate error", "error [deg]", {}, {}, {}, "EKF 3 sigma"};
  const char* axes[] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string truth = axes[i], est = "est_" + truth, band = "est_3sigma_" + truth;
    if (!table.has(truth) || !table.has(est)) continue;
    std::vector<double> e = table.column(est);
    const std::vector<double>& t = table.column(truth);
    for (size_t k = 0; k < e.size(); ++k) e[k] = std::remainder(e[k] - t[k], 2.0 * kPi) * 180.0 / kPi;
    d.series.push_back({"e_" + truth, e, i, LineKind::kSolid});
    if (!table.has(band)) continue;
    const std::vector<double> sigma = scaled(table.column(band), 180.0 / kPi);
    d.series.push_back({"", sigma, i, LineKind::kDashed});
    d.series.push_back({"", scaled(sigma, -1.0), i, LineKind::kDashed});
  }
  if (d.series.empty() || !table.has("t")) {
    r.skipped_reason = "no estimate columns est_roll, est_pitch, est_yaw";
    return r;
  }
  d.t_s = table.column("t");
  r.data = std::move(d);
  return r;
}

// The normal force on each contact shape, and (dashed) a force controller's command where logged.
// Shapes that never touched are left out (the airframe's nine would crowd out the tool's line).
GroupResult contact_group(const TrajectoryTable& table, const RotorLimits&) {
  std::vector<ColumnSpec> specs;
  for (const ColumnSpec& c : matching(table, "c_", "_fn", false)) {
    const std::vector<double>& v = table.column(c.column);
    if (std::any_of(v.begin(), v.end(), [](double f) { return f != 0.0; })) specs.push_back(c);
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    specs[i].color = static_cast<int>(i);
    specs[i].label = specs[i].column.substr(2, specs[i].column.size() - 5);  // the shape's name: c_roller_fn -> roller
  }
  if (table.has("press_force_cmd")) specs.push_back({"press_force_cmd", "", static_cast<int>(specs.size()), LineKind::kDashed});
  GroupResult r = from_specs(table, {"contact", "Contact normal forces", "force", {}, {}, {}, "commanded"}, specs);
  if (specs.empty()) r.skipped_reason = "no contact force columns c_NAME_fn";
  return r;
}

GroupResult ground_effect_group(const TrajectoryTable& table, const RotorLimits&) {
  const std::vector<ColumnSpec> specs = matching(table, "ge", "", true);
  GroupResult r = from_specs(table, {"ground_effect", "Ground effect T_IGE / T_OGE", "thrust ratio", {}, {}, {}, ""}, specs);
  if (specs.empty()) r.skipped_reason = "no ground-effect columns ge1..geN";
  return r;
}

GroupResult arm_joints_group(const TrajectoryTable& table, const RotorLimits&) { return arm_group("arm_joints", table); }
GroupResult arm_torques_group(const TrajectoryTable& table, const RotorLimits&) { return arm_group("arm_torques", table); }

// The scope groups, in the order figures and panels list them. A new group is its builder above and one
// line here. Optional groups are logged only by some models (planar, arm, contact...): left out without
// a "skipped" note when their columns are absent.
struct GroupEntry {
  const char* name;
  bool optional;
  bool in_figures;  // false: a panel only (height repeats the position figure's z)
  GroupResult (*build)(const TrajectoryTable& table, const RotorLimits& limits);
};
constexpr GroupEntry kGroups[] = {
    {"position", false, true, position_group},
    {"attitude", false, true, attitude_group},
    {"yaw", false, true, yaw_group},
    {"height", true, false, height_group},
    {"velocity", false, true, velocity_group},
    {"rates", false, true, rates_group},
    {"rotors", false, true, rotors_group},
    {"thrust", false, true, thrust_group},
    {"torques", false, true, torques_group},
    {"planar", true, true, planar_group},
    {"wind", true, true, wind_group},
    {"position_error", true, true, position_error_group},
    {"contact", true, true, contact_group},
    {"ground_effect", true, true, ground_effect_group},
    {"arm_joints", true, true, arm_joints_group},
    {"arm_torques", true, true, arm_torques_group},
    {"controller", true, true, controller_group},
    {"estimate_error", true, true, estimate_error_group},
};

const GroupEntry* find_group(const std::string& name) {
  for (const GroupEntry& g : kGroups) {
    if (name == g.name) return &g;
  }
  return nullptr;
}

GroupResult group_in_base_units(const std::string& name, const TrajectoryTable& table, const RotorLimits& limits) {
  const GroupEntry* g = find_group(name);
  if (!g) throw std::invalid_argument("unknown scope group '" + name + "'");
  return g->build(table, limits);
}

}  // namespace

std::vector<std::string> scope_group_names() {
  std::vector<std::string> names;
  for (const GroupEntry& g : kGroups) names.emplace_back(g.name);
  return names;
}

std::vector<std::string> scope_figure_group_names() {
  std::vector<std::string> names;
  for (const GroupEntry& g : kGroups) {
    if (g.in_figures) names.emplace_back(g.name);
  }
  return names;
}

bool scope_group_is_optional(const std::string& name) {
  const GroupEntry* g = find_group(name);
  return g && g->optional;
}

GroupResult build_scope_group_base_units(const std::string& name, const TrajectoryTable& table,
                                         const RotorLimits& limits) {
  return group_in_base_units(name, table, limits);
}

GroupResult build_scope_group(const std::string& name, const TrajectoryTable& table, const RotorLimits& limits) {
  GroupResult r = group_in_base_units(name, table, limits);
  if (r.data) apply_axis_unit(&*r.data);  // e.g. torques of a few mN·m in mN·m, not "(x10^-3)"
  return r;
}

}  // namespace rotorlab
