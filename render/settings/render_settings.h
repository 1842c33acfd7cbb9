#pragma once
// RenderSettings: the scene's `render:` section plus command-line overrides.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/named_tree.h"
#include "sim/model/world.h"

namespace rotorlab {

class YamlSection;  // core/yaml/yaml_fields.h (the scene layer): only the readers below take one

enum class GlBackendKind { kOsmesa, kEgl };
enum class CameraMode { kAuto, kFixed, kFollow, kOrbit, kChase, kTop, kSide };

struct CameraSettings {
  CameraMode mode = CameraMode::kAuto;          // auto: frame the whole flight
  Eigen::Vector3d position_m{-4.0, -6.0, 3.0};  // fixed
  Eigen::Vector3d target_m{0.0, 0.0, 1.0};      // fixed
  double fov_deg = 45.0;
  double distance_m = 4.0;                      // follow, orbit, chase
  double orbit_period_s = 20.0;
  double height_m = 1.5;                        // follow/chase elevation above the airframe
  // Auto, follow and orbit: the side the camera looks from, the azimuth of the eye seen from the vehicle
  // (degrees from +x towards +y). Unset: the 3/4 view from the -x, -y quadrant (about -127 degrees).
  std::optional<double> azimuth_deg;
};

// A mesh part attached to the airframe body, optionally through a chain of named joints.
struct PartSettings {
  std::string name;
  std::string mesh_file;                        // .obj, .stl, .gltf or .glb; relative to the scene file
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();        // in the parent frame
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();
  double scale = 1.0;
  Eigen::Vector3d color_rgb{0.8, 0.8, 0.8};
  std::string parent;                           // "" = body, or another part's name
  std::string joint_column;                     // CSV column with the joint angle in rad ("" = fixed)
  Eigen::Vector3d joint_axis = Eigen::Vector3d::UnitY();      // joint rotation axis in the part frame
  // A part that joins its parent during the run (the arm's payload, render/view/arm_parts.h): rides on it from
  // the first row where this column is 1 on; before, it waits at the world pose it has at that row, moved
  // back along detached_velocity_m_s (its support's motion). Never 1: not drawn. "" = always attached.
  std::string attach_column;
  Eigen::Vector3d detached_velocity_m_s = Eigen::Vector3d::Zero();
};

// A span of trajectory time played at its own speed (slow motion, or faster), in place of the base
// playback_speed: `--slow 8:10@0.5` plays 8..10 s at half real time. Speeds are absolute, not multiplied
// by the base speed, so the HUD marker ("0.5×") says how fast the viewer sees the flight.
struct SpeedSegment {
  double from_s = 0.0;
  double to_s = 0.0;
  double speed = 1.0;
};
constexpr double kMinSegmentSpeed = 0.01;   // bounds the frame count: 1 s at 0.01 is 100 s of video
constexpr double kMaxSegmentSpeed = 100.0;

// `render.forces`: arrows drawn to scale (scale_m_per_N metres per newton) for each contact shape's force
// (trajectory columns c_NAME_fx/fy/fz, at the shape on the body) and each rotor's thrust (C_T w^2 along its
// axis at the hub, times geN where the run logged ground effect).
struct ContactMarker {
  std::string name;                                   // the shape: columns c_NAME_fx, _fy, _fz
  Eigen::Vector3d body_point_m = Eigen::Vector3d::Zero();  // where the arrow starts, body frame
};
struct ForceArrows {
  bool contact = false;
  bool rotors = false;
  double scale_m_per_N = 0.05;
  std::vector<ContactMarker> contact_shapes;  // filled from the scene's contact section
};

struct RenderSettings {
  // Output
  int width_px = 1280;
  int height_px = 720;
  double fps = 30.0;
  double playback_speed = 1.0;                  // 2 = time-lapse x2, 0.5 = slow motion
  std::vector<SpeedSegment> speed_segments;     // sorted by from_s, disjoint (checked_speed_segments)
  double start_s = std::numeric_limits<double>::quiet_NaN();  // NaN: trajectory start
  double end_s = std::numeric_limits<double>::quiet_NaN();    // NaN: trajectory end
  int crf = 22;
  std::string x264_preset = "superfast";
  GlBackendKind backend = GlBackendKind::kOsmesa;
  // Look
  int msaa_samples = 4;                         // 0 or 1: none
  bool fxaa = false;                            // FXAA 3.11 post-process pass after the (resolved) scene
  bool msaa_whole_frame = false;                // multisample sky and ground too (slower; docs/rendering.md "Anti-aliasing" has its cost)
  // Layered MSAA: a frame of up to msaa_layer_max_pixels pixels is multisampled in one band (drawn as before
  // bands existed); a larger one in bands of the frame's width and at most msaa_band_max_pixels pixels (and no
  // more than msaa_layer_max_pixels), drawn one after the other. The 4-sample colour and depth buffers of a
  // whole 1080p frame would be 66 MB; bands of 240 rows take 15 MB, as fast as 480 rows (bench_render_bench
  // 1080p, still and follow cameras, paired: 0.98-0.99 of the wall time). Not scene keys; tests set them to
  // force bands.
  int msaa_layer_max_pixels = 1280 * 720;
  int msaa_band_max_pixels = 1920 * 240;
  // A still camera keeps the frame's static part (everything but what moves with the airframe) and redraws
  // only the rectangles that changed. Not a scene key; tests turn it off for the one-pass reference picture.
  bool keep_still_frame = true;
  bool shadows = true;
  bool hud = true;
  std::string title;                            // HUD title ("" = scene file name)
  bool trail = true;
  // The trail tube's radius (the reference's is half of it); unset: 0.4 % of the flight's size, 12..100 mm.
  std::optional<double> trail_radius_m;
  bool reference_path = true;
  bool body_axes = false;
  // x, y, z arrows on the ground, a metric reference: beside the flight (at the corner of its footprint the
  // camera sees behind it and to its left, clear of where the vehicle flies) unless placed.
  bool world_axes = true;
  double world_axes_length_m = 0.5;
  std::optional<Eigen::Vector3d> world_axes_position_m;
  CameraSettings camera;
  std::vector<Obstacle> world;                 // the scene's world (Scene::world), drawn
  double ground_height_m = 0.0;                // the ground plane drawn at z = world.ground.height_m
  ForceArrows forces;                           // `forces:` contact and thrust arrows
  std::vector<PartSettings> parts;
  bool hide_default_airframe = false;           // a scene's own mesh replaces the generated airframe
  // Several runs in one video (rotorlab render --trajectory A --trajectory B): this run's colour for its
  // airframe body and trail (unset: the usual colours). Set by the command, not by the render: section.
  std::optional<Eigen::Vector3d> run_color_rgb;
  std::string scene_dir;                        // for resolving relative mesh paths
};

// The part tree's one check (core/named_tree.h): fills `order` parents first, or returns the problem.
TreeProblem order_parts(const std::vector<PartSettings>& parts, std::vector<size_t>& order);

constexpr size_t kMaxSpeedSegments = 100;
// What is wrong with one segment ("" if nothing): from < to, both finite, speed in
// [kMinSegmentSpeed, kMaxSegmentSpeed].
std::string speed_segment_problem(const SpeedSegment& segment);
// Index of a segment overlapping segments[i] among those before it, or -1. Segments that only touch
// (8:10 then 10:12) do not overlap.
int overlapping_speed_segment(const std::vector<SpeedSegment>& segments, size_t i);
// "8:10@0.5", the command-line spelling, for messages.
std::string speed_segment_text(const SpeedSegment& segment);
// The playback speed at trajectory time t: the segment's holding t (from <= t < to), else `base_speed`.
double playback_speed_at(double base_speed, const std::vector<SpeedSegment>& segments, double t_s);
// The segment holding t, or nullptr.
const SpeedSegment* speed_segment_at(const std::vector<SpeedSegment>& segments, double t_s);

// Reads the `render:` section (absent section: defaults). Errors are InputError with file:line. Its
// `world` list belongs to the scene's world (sim/loader/scene_world.h reads it); `world` here stays empty.
RenderSettings parse_render_settings(const YamlSection& render_section, const std::string& scene_dir);

}  // namespace rotorlab
