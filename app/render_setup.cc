#include "app/render_setup.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "app/command.h"
#include "core/input_error.h"
#include "plot/scope_panels.h"
#include "render/mesh/mesh.h"
#include "render/view/arm_parts.h"
#include "render/view/draw_scene.h"
#include "sim/run/flight_checks.h"
#include "sim/loader/scene_document.h"

namespace rotorlab {

RenderSettings settings_from_scene(const Scene& scene) {
  const YamlSection root = scene_root(scene);
  const std::string dir = std::filesystem::path(scene.file).parent_path().string();
  RenderSettings r = parse_render_settings(
      root.has("render") ? root.child("render") : YamlSection(YAML::Node(YAML::NodeType::Map), scene.file, "render"),
      dir.empty() ? "." : dir);
  r.world = scene.world.obstacles;  // drawn from the model's world, the one the vehicle flies in
  r.ground_height_m = scene.world.ground.height_m;  // where the simulation's ground is
  if (const ContactConfig* contact = find_force_element<ContactConfig>(scene)) {
    for (const ContactShape& c : contact->shapes) {
      r.forces.contact_shapes.push_back({c.name, 0.5 * (c.from_m + c.to_m)});
    }
  }
  const std::vector<PartSettings> arm = arm_parts(scene.arm);  // and its arm, moved by the q_<joint> columns
  r.parts.insert(r.parts.end(), arm.begin(), arm.end());
  return r;
}

std::unique_ptr<FrameOverlay> panels_for(const Scene* scene, const TrajectorySampler& trajectory,
                                         const std::vector<std::string>& args, const RenderSettings& settings) {
  const std::string spec = flag_value(args, "--panels", "");
  PanelLayout layout;
  std::string where = "--panels";
  if (!spec.empty()) {
    layout = parse_panels_option(spec, "--panels");
  } else if (scene != nullptr && scene_root(*scene).has("panels")) {
    const YamlSection section = scene_root(*scene).child("panels");
    layout = read_panel_layout(section);
    where = section.where("groups");
  } else {
    return nullptr;
  }
  const std::string note = readable_layout_note(layout, settings.width_px, settings.height_px);
  if (!note.empty()) std::fprintf(stderr, "rotorlab: note: panels: %s\n", note.c_str());
  return make_scope_panels(layout, trajectory, where, settings.start_s, settings.end_s);
}

void check_panels_fit(const Scene* scene, const RenderSettings& settings, const std::vector<std::string>& args) {
  const std::string spec = flag_value(args, "--panels", "");
  std::string where = "option --panels '" + spec + "'";
  PanelLayout layout;
  if (!spec.empty()) {
    layout = parse_panels_option(spec, "--panels");
  } else if (scene != nullptr && scene_root(*scene).has("panels")) {
    const YamlSection section = scene_root(*scene).child("panels");
    layout = read_panel_layout(section);
    where = section.where();
  } else {
    return;  // no panels
  }
  const std::string problem = panel_size_problem(layout, settings.width_px, settings.height_px);
  if (!problem.empty()) throw InputError(where + ": " + problem);
}

namespace {

// "FILE:LINE: field 'render.SECTION.KEY'" as far down as the document goes.
std::string render_where(const Scene& scene, const std::string& section, const std::string& key) {
  const YamlSection root = scene_root(scene);
  if (!root.has("render")) return scene.file + ":1: field 'render." + section + "." + key + "'";
  const YamlSection render = root.child("render");
  if (!render.has(section) || !render.child(section).node().IsMap()) return render.where(section);
  return render.child(section).where(key);
}

// The line of render.parts[i].KEY; a part the arm section adds (after the listed ones) is named by arm's line.
std::string part_where(const Scene& scene, size_t i, const std::string& key) {
  const YamlSection root = scene_root(scene);
  if (root.has("render") && root.child("render").has("parts")) {
    const std::vector<YamlSection> parts = root.child("render").items("parts");
    if (i < parts.size()) return parts[i].where(key);
  }
  return root.has("arm") ? root.where("arm") : scene.file + ":1: field 'arm'";
}

void check_mesh_file(const std::string& path, const std::string& where, std::set<std::string>& checked) {
  if (!checked.insert(path).second) return;
  try {
    load_mesh(path);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

}  // namespace

void check_drawable(const Scene& scene, const RenderSettings& settings, const std::vector<std::string>& columns) {
  const auto has = [&](const std::string& c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
  if (settings.forces.contact && settings.forces.contact_shapes.empty()) {
    throw InputError(render_where(scene, "forces", "contact") + ": the scene has no contact section, so there are "
                     "no contact forces to draw; allowed: forces.contact: false, or add a contact: section");
  }
  for (const ContactMarker& c : settings.forces.contact ? settings.forces.contact_shapes : std::vector<ContactMarker>{}) {
    if (!has("c_" + c.name + "_fx")) {
      throw InputError(render_where(scene, "forces", "contact") + ": the trajectory has no column 'c_" + c.name +
                       "_fx'; allowed: a trajectory simulated with this scene's contact section");
    }
  }
  std::set<std::string> meshes;
  for (size_t i = 0; i < settings.parts.size(); ++i) {
    const PartSettings& p = settings.parts[i];
    for (const std::string* column : {&p.joint_column, &p.attach_column}) {
      if (column->empty() || has(*column)) continue;
      const std::string key = column == &p.joint_column ? "joint" : "attach";  // attach: the arm's payload
      std::string joints;
      for (const std::string& c : columns) joints += c.rfind("q_", 0) == 0 ? (joints.empty() ? "" : ", ") + c : "";
      throw InputError(part_where(scene, i, key) + ": the trajectory has no column '" + *column + "'; allowed: " +
                       "one of its columns (its joint columns: " + (joints.empty() ? "none; an arm: section logs q_<joint>" : joints) + ")");
    }
    check_mesh_file(resolve_scene_path(p.mesh_file, settings.scene_dir), part_where(scene, i, "mesh"), meshes);
  }
  for (const Obstacle& w : settings.world) {
    if (w.shape == WorldShape::kMesh) check_mesh_file(resolve_scene_path(w.mesh_file, settings.scene_dir), w.where, meshes);
  }
}

Airframe airframe_by_rotor_columns(const TrajectorySampler& trajectory) {
  int rotors = 0;
  while (trajectory.has("w" + std::to_string(rotors + 1))) ++rotors;
  const std::string preset = rotors == 6 ? "hexa_x" : rotors == 8 ? "octo_x" : "quad_x";
  Airframe a;
  a.name = preset;
  a.arm_length_m = 0.17;  // the default scene's Hummingbird
  RotorDefaults defaults;
  defaults.propeller_radius_m = 0.1;
  a.rotors = preset_rotors(preset, a.arm_length_m, defaults);
  return a;
}

std::string hud_title(const RenderSettings& settings, const std::string& scene_file, const std::string& csv) {
  if (!settings.title.empty()) return settings.title;
  return std::filesystem::path(scene_file.empty() ? csv : scene_file).stem().string();
}

std::vector<HudWarning> hud_warnings(const Scene* scene, const TrajectoryTable& trajectory) {
  std::vector<HudWarning> rows;
  if (!scene) return rows;
  for (const FlightViolation& v : check_flight(trajectory, flight_limits_for(*scene))) {
    char value[32];
    const char* label = "";
    switch (v.kind) {
      case FlightFinding::kBelowFloor: label = "below floor"; std::snprintf(value, sizeof value, "%.2f m", v.value_m); break;
      case FlightFinding::kOutsideVolume: label = "far away"; std::snprintf(value, sizeof value, "%.0f m", v.value_m); break;
      case FlightFinding::kCrashed: label = "crashed"; std::snprintf(value, sizeof value, "%.1f m/s", v.value_m); break;
      case FlightFinding::kSaturated: label = "saturated"; std::snprintf(value, sizeof value, "%.1f s", v.value_m); break;
    }
    rows.push_back({v.t_s, label, value});
  }
  return rows;
}

}  // namespace rotorlab
