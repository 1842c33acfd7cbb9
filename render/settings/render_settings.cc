#include "render/settings/render_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/input_limits.h"
#include "core/yaml/yaml_fields.h"
#include "render/settings/render_overrides.h"
#include "render/settings/setting_names.h"
#include "sim/loader/scene_world.h"

namespace rotorlab {
namespace {


int frame_side(const YamlSection& s, const std::string& key, int fallback) {
  const int px = s.integer(key, fallback);
  if (!is_valid_frame_side(px)) {
    s.fail(key, "must be an even number of pixels between 2 and " + std::to_string(kMaxFrameSide_px) +
                    " (H.264 yuv420p needs even sizes), got " + std::to_string(px));
  }
  return px;
}

CameraSettings parse_camera(const YamlSection& s) {
  s.check_keys({"mode", "position_m", "target_m", "fov_deg", "distance_m", "height_m", "orbit_period_s", "azimuth_deg"});
  CameraSettings c;
  const std::string mode = s.choice("mode", camera_mode_names(), "auto");
  c.mode = camera_mode_named(mode).mode;
  c.position_m = s.vec3("position_m", c.position_m);
  c.target_m = s.vec3("target_m", c.target_m);
  c.fov_deg = s.number("fov_deg", c.fov_deg);
  if (!(c.fov_deg >= 5.0 && c.fov_deg <= 150.0)) s.fail("fov_deg", "must be between 5 and 150 degrees");
  c.distance_m = s.positive("distance_m", c.distance_m);
  c.height_m = s.number("height_m", c.height_m);
  c.orbit_period_s = s.number("orbit_period_s", c.orbit_period_s);
  if (s.has("azimuth_deg")) {
    c.azimuth_deg = s.number("azimuth_deg", 0.0);
    if (!(std::abs(*c.azimuth_deg) <= 360.0)) s.fail("azimuth_deg", "must be between -360 and 360 degrees");
  }
  if (c.orbit_period_s == 0.0) s.fail("orbit_period_s", "must not be 0 (seconds per turn; negative turns clockwise)");
  if (c.mode == CameraMode::kFixed && (c.position_m - c.target_m).norm() < 1e-6) {
    s.fail("target_m", "must differ from position_m (the camera looks from position_m at target_m)");
  }
  return c;
}

PartSettings parse_part(const YamlSection& s, const std::string& scene_dir) {
  s.check_keys({"name", "mesh", "position_m", "roll_pitch_yaw", "roll_pitch_yaw_deg", "scale", "color",
                "parent", "joint", "joint_axis"});
  PartSettings p;
  p.name = s.text("name");
  if (p.name.empty()) s.fail("name", "must not be empty");
  p.mesh_file = read_mesh_file(s, scene_dir);
  p.position_m = s.vec3("position_m", p.position_m);
  p.roll_pitch_yaw_rad = read_rotation(s);
  p.scale = s.positive("scale", p.scale);
  p.color_rgb = read_color(s, p.color_rgb);
  p.parent = s.text("parent", "");
  p.joint_column = s.text("joint", "");
  p.joint_axis = s.vec3("joint_axis", p.joint_axis);
  if (p.joint_axis.norm() < 1e-9) s.fail("joint_axis", "must not be [0, 0, 0] (the axis the joint turns about)");
  p.joint_axis.normalize();
  return p;
}

// Names unique, parents exist, and no part is its own ancestor.
void check_part_tree(const std::vector<YamlSection>& items, const std::vector<PartSettings>& parts) {
  std::vector<size_t> order;
  const TreeProblem problem = order_parts(parts, order);
  if (!problem) return;
  const size_t i = problem.index;
  const std::string& name = parts[i].name;
  const std::string& parent = parts[i].parent;
  std::vector<std::string> names;
  for (const auto& p : parts) names.push_back(p.name);
  switch (problem.kind) {
    case TreeProblem::Kind::kNone:
      return;
    case TreeProblem::Kind::kDuplicateName:
      items[i].fail("name", "part name '" + name + "' is already used by parts[" + std::to_string(problem.other) +
                                "]; names must be unique");
    case TreeProblem::Kind::kUnknownParent:
      items[i].fail("parent", "no part is named '" + parent + "'; did you mean '" +
                                  closest_name(parent, names) + "'? (leave it out to attach to the body)");
    case TreeProblem::Kind::kLoop:
      items[i].fail("parent", "parts form a loop through '" + name + "'");
  }
}

// render.slow: [{from_s, to_s, speed}], each checked at its own line, returned in time order.
std::vector<SpeedSegment> parse_speed_segments(const YamlSection& s) {
  const std::vector<YamlSection> items = s.items("slow");
  if (items.size() > kMaxSpeedSegments) {
    s.fail("slow", "at most " + std::to_string(kMaxSpeedSegments) + " segments, got " + std::to_string(items.size()));
  }
  std::vector<SpeedSegment> segments;
  for (size_t i = 0; i < items.size(); ++i) {
    const YamlSection& item = items[i];
    item.check_keys({"from_s", "to_s", "speed"});
    segments.push_back({item.number("from_s"), item.number("to_s"), item.number("speed")});
    const std::string problem = speed_segment_problem(segments.back());
    if (!problem.empty()) item.fail("", problem);
    const int other = overlapping_speed_segment(segments, i);
    if (other >= 0) {
      item.fail("from_s", speed_segment_text(segments[i]) + " overlaps slow[" + std::to_string(other) + "] " +
                              speed_segment_text(segments[static_cast<size_t>(other)]) +
                              "; segments may touch but not overlap");
    }
  }
  std::sort(segments.begin(), segments.end(), [](const SpeedSegment& a, const SpeedSegment& b) { return a.from_s < b.from_s; });
  return segments;
}

}  // namespace

TreeProblem order_parts(const std::vector<PartSettings>& parts, std::vector<size_t>& order) {
  std::vector<std::string> names, parents;
  for (const auto& p : parts) {
    names.push_back(p.name);
    parents.push_back(p.parent);
  }
  return order_tree(names, parents, order);
}

std::string speed_segment_text(const SpeedSegment& g) {
  char text[96];
  std::snprintf(text, sizeof(text), "%g:%g@%g", g.from_s, g.to_s, g.speed);
  return text;
}

std::string speed_segment_problem(const SpeedSegment& g) {
  if (!std::isfinite(g.from_s) || !std::isfinite(g.to_s)) return "the times must be finite numbers of seconds";
  if (!(g.to_s > g.from_s)) {
    return "the segment " + speed_segment_text(g) + " ends before it starts; write FROM:TO with FROM < TO (seconds)";
  }
  if (!(g.speed >= kMinSegmentSpeed && g.speed <= kMaxSegmentSpeed)) {
    char text[160];
    std::snprintf(text, sizeof(text), "the speed must be %g .. %g (0.5 = half real time), got %g", kMinSegmentSpeed,
                  kMaxSegmentSpeed, g.speed);
    return text;
  }
  return "";
}

int overlapping_speed_segment(const std::vector<SpeedSegment>& segments, size_t i) {
  for (size_t j = 0; j < i; ++j) {
    if (segments[i].from_s < segments[j].to_s && segments[j].from_s < segments[i].to_s) return static_cast<int>(j);
  }
  return -1;
}

const SpeedSegment* speed_segment_at(const std::vector<SpeedSegment>& segments, double t_s) {
  for (const SpeedSegment& g : segments) {
    if (t_s >= g.from_s && t_s < g.to_s) return &g;
  }
  return nullptr;
}

double playback_speed_at(double base_speed, const std::vector<SpeedSegment>& segments, double t_s) {
  const SpeedSegment* g = speed_segment_at(segments, t_s);
  return g ? g->speed : base_speed;
}

RenderSettings parse_render_settings(const YamlSection& s, const std::string& scene_dir) {
  s.check_keys({"width", "height", "fps", "speed", "start_s", "end_s", "crf", "preset", "gl", "msaa", "aa", "shadows",
                "hud", "title", "trail", "reference_path", "body_axes", "world_axes", "hide_default_airframe", "camera",
                "world", "parts", "slow", "forces", "trail_radius_m"});
  RenderSettings r;
  r.scene_dir = scene_dir;
  r.width_px = frame_side(s, "width", r.width_px);
  r.height_px = frame_side(s, "height", r.height_px);
  r.fps = s.positive("fps", r.fps);
  if (r.fps > 1000.0) s.fail("fps", "must be at most 1000 frames per second");
  r.playback_speed = s.positive("speed", r.playback_speed);
  if (s.has("slow")) r.speed_segments = parse_speed_segments(s);
  r.start_s = s.number("start_s", r.start_s);
  r.end_s = s.number("end_s", r.end_s);
  if (s.has("start_s") && s.has("end_s") && !(r.end_s > r.start_s)) s.fail("end_s", "must be after start_s");
  r.crf = s.integer("crf", r.crf);
  if (r.crf < 0 || r.crf > 51) s.fail("crf", "must be an integer 0..51 (0 lossless, 22 default, 51 worst)");
  r.x264_preset = s.choice("preset", x264_presets(), r.x264_preset);
  r.backend = gl_backend_named(s.choice("gl", gl_backend_names(), "osmesa"));
  r.msaa_samples = s.integer("msaa", r.msaa_samples);
  if (!is_valid_msaa(r.msaa_samples)) s.fail("msaa", "allowed: 0, 1, 2, 4, 8 (samples per pixel)");
  if (s.has("msaa")) r.fxaa = r.msaa_whole_frame = false;  // msaa: N is aa: msaaN, as --msaa N is
  if (s.has("aa") && s.has("msaa")) s.fail("aa", "give either aa: or the older msaa:, not both");
  if (s.has("aa")) set_aa_mode(r, s.choice("aa", aa_mode_names(), aa_mode_name(r)));
  r.shadows = s.boolean("shadows", r.shadows);
  r.hud = s.boolean("hud", r.hud);
  r.title = s.text("title", r.title);
  if (r.title.size() > InputLimits::kMaxTitleBytes) {
    s.fail("title", std::to_string(r.title.size()) + " bytes, more than the limit of " +
                        std::to_string(InputLimits::kMaxTitleBytes) + " (docs/reference/limits-and-exit-codes.md \"Input limits\")");
  }
  r.trail = s.boolean("trail", r.trail);
  if (s.has("trail_radius_m")) {
    r.trail_radius_m = s.positive("trail_radius_m", 0.0);
    if (*r.trail_radius_m > 1.0) s.fail("trail_radius_m", "must be at most 1 m (a tube's radius; default: from the flight's size)");
  }
  r.reference_path = s.boolean("reference_path", r.reference_path);
  r.body_axes = s.boolean("body_axes", r.body_axes);
  if (s.has("world_axes")) {
    const YamlSection axes = s.child("world_axes");
    axes.check_keys({"show", "length_m", "position_m"});
    r.world_axes = axes.boolean("show", r.world_axes);
    r.world_axes_length_m = axes.positive("length_m", r.world_axes_length_m);
    if (axes.has("position_m")) r.world_axes_position_m = axes.vec3("position_m");
  }
  r.hide_default_airframe = s.boolean("hide_default_airframe", r.hide_default_airframe);
  if (s.has("forces")) {
    const YamlSection f = s.child("forces");
    f.check_keys({"contact", "rotors", "scale_m_per_N"});
    r.forces.contact = f.boolean("contact", r.forces.contact);
    r.forces.rotors = f.boolean("rotors", r.forces.rotors);
    r.forces.scale_m_per_N = f.positive("scale_m_per_N", r.forces.scale_m_per_N);
  }
  if (s.has("camera")) r.camera = parse_camera(s.child("camera"));
  if (s.has("parts")) {
    const std::vector<YamlSection> items = s.items("parts");
    for (const auto& item : items) r.parts.push_back(parse_part(item, scene_dir));
    check_part_tree(items, r.parts);
  }
  return r;
}

}  // namespace rotorlab
