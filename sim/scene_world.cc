#include "sim/scene_world.h"

#include <cstdio>
#include <vector>

#include "sim/angles.h"
#include "sim/data_dir.h"
#include "sim/input_error.h"

namespace rotorlab {
namespace {

Obstacle read_obstacle(const YamlSection& s, const std::string& scene_dir) {
  Obstacle o;
  o.where = s.where();
  const bool mesh = s.choice("shape", {"box", "mesh"}, s.has("mesh") ? "mesh" : "box") == "mesh";
  if (mesh) {
    s.check_keys({"shape", "mesh", "position_m", "roll_pitch_yaw", "roll_pitch_yaw_deg", "color"});
    o.shape = Obstacle::Shape::kMesh;
    o.mesh_file = read_mesh_file(s, scene_dir);
  } else {
    s.check_keys({"shape", "position_m", "size_m", "roll_pitch_yaw", "roll_pitch_yaw_deg", "color", "friction"});
    o.size_m = s.vec3("size_m", o.size_m);
    if (o.size_m.minCoeff() <= 0.0) s.fail("size_m", "box extents must all be > 0 metres");
    o.friction = s.number("friction", o.friction);
    if (!(o.friction >= 0.0)) s.fail("friction", "must be >= 0 (Coulomb coefficient, e.g. 0.5)");
  }
  o.position_m = s.vec3("position_m", o.position_m);
  o.roll_pitch_yaw_rad = read_rotation(s);
  o.color_rgb = read_color(s, o.color_rgb);
  return o;
}

}  // namespace

World read_world(const YamlSection& root, const std::string& scene_dir) {
  World w;
  std::vector<YamlSection> items;
  const bool legacy = root.has("render") && root.child("render").has("world");
  if (root.has("world")) {
    const YamlSection world = root.child("world");
    world.check_keys({"objects"});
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
    std::snprintf(text, sizeof text, "the box overlaps the vehicle at its start: its centre [%g, %g, %g] is %.3g m "
                  "from the box, less than the vehicle's radius %.3g m (",
                  position_m.x(), position_m.y(), position_m.z(), d, radius_m);
    throw InputError(o.where + ": " + text + initial_where + "); move one of them");
  }
}

}  // namespace rotorlab
