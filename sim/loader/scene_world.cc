#include "sim/loader/scene_world.h"

#include <cstdio>
#include <vector>

#include "core/angles.h"
#include "core/data_dir.h"
#include "core/input_error.h"
#include "core/rotations.h"

namespace rotorlab {
namespace {

// friction (kinetic) and friction_static (default: the kinetic one), 0 <= kinetic <= static.
void read_friction(const YamlSection& s, double& kinetic, double& static_coefficient) {
  kinetic = s.number("friction", kinetic);
  if (!(kinetic >= 0.0)) s.fail("friction", "must be >= 0 (kinetic Coulomb coefficient, e.g. 0.5)");
  static_coefficient = s.number("friction_static", kinetic);
  if (!(static_coefficient >= kinetic)) {
    s.fail("friction_static", "(" + format_number(static_coefficient) + ") is below friction (" +
                                  format_number(kinetic) + "); allowed: friction_static >= friction >= 0");
  }
}

// A plane's orientation: roll_pitch_yaw turns its +z (the outward normal), or `normal` gives it directly.
Eigen::Vector3d read_plane_rotation(const YamlSection& s) {
  if (!s.has("normal")) return read_rotation(s);
  if (s.has("roll_pitch_yaw") || s.has("roll_pitch_yaw_deg")) {
    s.fail("normal", "give normal or roll_pitch_yaw(_deg), not both");
  }
  const Eigen::Vector3d n = s.vec3("normal");
  if (!(n.norm() > 1e-9)) s.fail("normal", "must not be zero; allowed: any direction (normalised)");
  return roll_pitch_yaw(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n.normalized()));
}

Obstacle read_obstacle(const YamlSection& s, const std::string& scene_dir) {
  Obstacle o;
  o.where = s.where();
  std::vector<std::string> names;
  for (const WorldShapeName& n : kWorldShapes) names.emplace_back(n.name);
  const std::string name = s.choice("shape", names, s.has("mesh") ? "mesh" : "box");
  for (const WorldShapeName& n : kWorldShapes) {
    if (name == n.name) o.shape = n.shape;
  }
  if (o.shape == WorldShape::kMesh) {
    s.check_keys({"shape", "mesh", "position_m", "roll_pitch_yaw", "roll_pitch_yaw_deg", "color"});
    o.mesh_file = read_mesh_file(s, scene_dir);
    o.roll_pitch_yaw_rad = read_rotation(s);
  } else if (o.shape == WorldShape::kPlane) {
    s.check_keys({"shape", "position_m", "normal", "roll_pitch_yaw", "roll_pitch_yaw_deg", "size_m", "color",
                  "friction", "friction_static"});
    o.size_m = s.vec3("size_m", Eigen::Vector3d(4.0, 4.0, 0.02));
    if (o.size_m.minCoeff() <= 0.0) s.fail("size_m", "the drawn slab's extents must all be > 0 metres");
    o.roll_pitch_yaw_rad = read_plane_rotation(s);
    read_friction(s, o.friction, o.friction_static);
  } else {
    s.check_keys({"shape", "position_m", "size_m", "roll_pitch_yaw", "roll_pitch_yaw_deg", "color", "friction",
                  "friction_static"});
    o.size_m = s.vec3("size_m", o.size_m);
    if (o.size_m.minCoeff() <= 0.0) s.fail("size_m", "box extents must all be > 0 metres");
    o.roll_pitch_yaw_rad = read_rotation(s);
    read_friction(s, o.friction, o.friction_static);
  }
  o.position_m = s.vec3("position_m", o.position_m);
  o.color_rgb = read_color(s, o.color_rgb);
  return o;
}

// `ground: false`, or `ground: {enabled, height_m, friction, friction_static}`.
Ground read_ground(const YamlSection& world) {
  Ground g;
  if (!world.has("ground")) return g;
  const YAML::Node node = world.node()["ground"];
  if (node.IsScalar()) {
    g.enabled = world.boolean("ground", true);
    return g;
  }
  const YamlSection s = world.child("ground");
  s.check_keys({"enabled", "height_m", "friction", "friction_static"});
  g.enabled = s.boolean("enabled", true);
  g.height_m = s.number("height_m", 0.0);
  read_friction(s, g.friction, g.friction_static);
  return g;
}

}  // namespace

World read_world(const YamlSection& root, const std::string& scene_dir) {
  World w;
  std::vector<YamlSection> items;
  const bool legacy = root.has("render") && root.child("render").has("world");
  if (root.has("world")) {
    const YamlSection world = root.child("world");
    world.check_keys({"objects", "ground"});
    w.ground = read_ground(world);
    if (legacy) {
      root.child("render").fail("world", "moved to the top-level section world.objects (this scene has both: "
                                         "give the objects once, under world.objects)");
    }
    if (world.has("objects")) items = world.items("objects");
  } else if (legacy) {
    items = root.child("render").items("world");
  }
  for (const YamlSection& item : items) w.obstacles.push_back(read_obstacle(item, scene_dir));
  return w;
}

std::string read_mesh_file(const YamlSection& s, const std::string& scene_dir) {
  std::vector<std::string> tried;
  const std::string found = find_mesh_file(s.text("mesh"), scene_dir, tried);
  if (found.empty()) {
    std::string list;
    for (const auto& p : tried) list += (list.empty() ? "" : ", ") + p;
    s.fail("mesh", "mesh file not found (tried " + list + ")");
  }
  return found;
}

Eigen::Vector3d read_rotation(const YamlSection& s) {
  if (s.has("roll_pitch_yaw") && s.has("roll_pitch_yaw_deg")) {
    s.fail("roll_pitch_yaw_deg", "give roll_pitch_yaw or roll_pitch_yaw_deg, not both");
  }
  if (s.has("roll_pitch_yaw_deg")) return s.vec3("roll_pitch_yaw_deg") * kRadPerDeg;
  return s.vec3("roll_pitch_yaw", Eigen::Vector3d::Zero());
}

Eigen::Vector3d read_color(const YamlSection& s, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d c = s.vec3("color", fallback);
  if (c.minCoeff() < 0.0 || c.maxCoeff() > 1.0) {
    s.fail("color", "components must be in [0, 1] ([r, g, b], e.g. [0.8, 0.2, 0.1])");
  }
  return c;
}

void check_clear_of_obstacles(const World& world, const Eigen::Vector3d& position_m, double radius_m,
                              const std::string& initial_where) {
  for (const Obstacle& o : world.obstacles) {
    const double d = o.signed_distance_m(position_m);
    if (d >= radius_m) continue;
    char text[320];
    const char* what = o.shape == WorldShape::kPlane ? "plane" : "box";
    std::snprintf(text, sizeof text, "the %s overlaps the vehicle at its start: its centre [%g, %g, %g] is %.3g m "
                  "from the %s, less than the vehicle's radius %.3g m (",
                  what, position_m.x(), position_m.y(), position_m.z(), d, what, radius_m);
    throw InputError(o.where + ": " + text + initial_where + "); move one of them");
  }
}

}  // namespace rotorlab
