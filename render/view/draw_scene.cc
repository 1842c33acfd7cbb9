#include "render/view/draw_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/angles.h"
#include "core/input_error.h"
#include "core/rotations.h"

namespace rotorlab {
namespace {

const Eigen::Vector4f kTrailColor{0.98f, 0.76f, 0.08f, 1.0f};

// A part of a run drawn in its run's colour: the colour at the part's own brightness, so shading between
// body, arms and motors still reads.
Eigen::Vector3f run_tint(const Eigen::Vector3f& part_rgb, const Eigen::Vector3d& run_rgb) {
  const float brightness = std::clamp(0.4f + part_rgb.mean(), 0.5f, 1.2f);
  return (run_rgb.cast<float>() * brightness).cwiseMin(1.0f);
}
const Eigen::Vector4f kReferenceColor{0.58f, 0.34f, 0.90f, 1.0f};
const Eigen::Vector4f kWaypointColor{0.70f, 0.50f, 0.98f, 1.0f};
const Eigen::Vector4f kGroundColor{0.80f, 0.80f, 0.77f, 1.0f};
const Eigen::Vector3f kWindColor{0.10f, 0.72f, 0.86f};  // cyan: apart from the axes, trail and reference
constexpr float kDiscAlpha = 0.65f;

Instance instance(const Eigen::Affine3d& world_from_mesh, const Eigen::Vector3f& rgb, float alpha = 1.0f) {
  Instance i;
  i.model = world_from_mesh.matrix().cast<float>();
  i.color_rgba << rgb, alpha;
  return i;
}

Batch& batch_for(std::vector<Batch>& batches, int mesh, bool moving) {
  for (Batch& b : batches) {
    if (b.mesh == mesh && b.index_count < 0 && b.moving == moving) return b;
  }
  batches.push_back({mesh, -1, {}, moving});
  return batches.back();
}

MeshData ground_quad() {
  MeshData quad;
  const Eigen::Vector3f up(0, 0, 1);
  for (const auto& c : {Eigen::Vector3f(-0.5f, -0.5f, 0), Eigen::Vector3f(0.5f, -0.5f, 0),
                        Eigen::Vector3f(0.5f, 0.5f, 0), Eigen::Vector3f(-0.5f, 0.5f, 0)}) {
    quad.add_vertex(c, up);
  }
  quad.indices = {0, 1, 2, 0, 2, 3};
  return quad;
}

// Arrow mesh (+z, 1 m) turned onto `axis` and scaled to `length_m`.
Eigen::Affine3d arrow_along(const Eigen::Affine3d& frame, const Eigen::Vector3d& axis, double length_m) {
  Eigen::Affine3d a = frame;
  a.rotate(rotation_z_to(axis));
  a.scale(length_m);
  return a;
}

// Where the world axes stand: on the ground at the corner of the flight's footprint (grown by the
// airframe and a margin) that lies farthest back and to the left as the camera looks, so the vehicle
// never flies through them and they seldom come between it and the camera.
Eigen::Vector3d beside_the_flight(const RenderSettings& settings, const std::vector<Eigen::Vector3d>& path_m,
                                  double radius_m) {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  if (!path_m.empty()) lo = hi = path_m.front().head<2>();
  for (const Eigen::Vector3d& p : path_m) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  // Grown by the airframe and a margin, then out to the next half metre: on a line of the ground grid's
  // half cells, and unmoved by small changes of the flight or the airframe.
  const double margin_m = radius_m + 0.3, snap_m = 0.5;
  lo = ((lo.array() - margin_m) / snap_m).floor() * snap_m;
  hi = ((hi.array() + margin_m) / snap_m).ceil() * snap_m;
  const CameraSettings& c = settings.camera;
  const double azimuth_rad = c.azimuth_deg ? *c.azimuth_deg * kRadPerDeg : std::atan2(-0.8, -0.6);
  Eigen::Vector2d forward = c.mode == CameraMode::kFixed ? Eigen::Vector2d((c.target_m - c.position_m).head<2>())
                                                          : Eigen::Vector2d(-std::cos(azimuth_rad), -std::sin(azimuth_rad));
  if (forward.norm() < 1e-9) forward = Eigen::Vector2d::UnitY();  // looking straight down
  forward.normalize();
  const Eigen::Vector2d left(-forward.y(), forward.x());
  Eigen::Vector2d best = lo;
  for (const Eigen::Vector2d& corner : {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
    if ((forward + left).dot(corner) > (forward + left).dot(best) + 1e-12) best = corner;
  }
  return Eigen::Vector3d(best.x(), best.y(), settings.ground_height_m);
}

}  // namespace

double default_trail_radius_m(double extent_m, double airframe_radius_m) {
  // A line, not a pole: thicker over a larger flight (seen from farther), but over a flight of up to 8 m
  // never more than a fortieth of the airframe's radius (7 mm beside a 0.27 m quadrotor's 0.54 m span), and
  // at least 4 mm (a pixel or two in a 640x360 frame of a few metres). Beyond 8 m the camera stands farther
  // off and that bound grows with the flight, or the trail would vanish.
  const double widest_m = std::max(0.004, 0.025 * airframe_radius_m) * std::max(1.0, extent_m / 8.0);
  return std::min(std::clamp(0.004 * extent_m, 0.004, 0.10), widest_m);
}

std::string resolve_scene_path(const std::string& path, const std::string& scene_dir) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || scene_dir.empty()) return p.string();
  return (std::filesystem::path(scene_dir) / p).string();
}

std::vector<std::string> DrawScene::mesh_files(const RenderSettings& settings) {
  std::vector<std::string> out;
  for (int m = 0; m < static_cast<int>(PartMesh::kCount); ++m) {
    out.push_back(part_mesh_path(part_mesh_file(static_cast<PartMesh>(m))));
  }
  for (const char* shipped : {"box.obj", "sphere.obj", "arrow.obj"}) out.push_back(part_mesh_path(shipped));
  for (const PartSettings& p : settings.parts) out.push_back(resolve_scene_path(p.mesh_file, settings.scene_dir));
  for (const Obstacle& w : settings.world) {
    if (w.shape == WorldShape::kMesh) out.push_back(resolve_scene_path(w.mesh_file, settings.scene_dir));
  }
  return out;
}

int DrawScene::mesh_file(const std::string& path) {
  const auto it = mesh_by_path_.find(path);
  if (it != mesh_by_path_.end()) return it->second;
  const int id = add_mesh_(load_mesh_(path));
  mesh_by_path_.emplace(path, id);
  return id;
}

DrawScene::DrawScene(const RenderSettings& settings, const Airframe& airframe, const TrajectorySampler& trajectory,
                     const AddMesh& add_mesh, const LoadMesh& load)
    : settings_(settings), trajectory_(trajectory), add_mesh_(add_mesh), load_mesh_(load),
      model_(build_airframe_model(airframe)), rotors_(airframe.rotors) {
  if (settings.forces.contact) {
    if (settings.forces.contact_shapes.empty()) {
      throw InputError("render.forces.contact: the scene has no contact shapes to draw forces for (add a contact: "
                       "section, or set forces.contact: false)");
    }
    for (const ContactMarker& c : settings.forces.contact_shapes) {
      if (!trajectory.has("c_" + c.name + "_fx")) {
        throw InputError("render.forces.contact: the trajectory has no column 'c_" + c.name +
                         "_fx' (simulate the scene with its contact section)");
      }
    }
  }
  for (int m = 0; m < static_cast<int>(PartMesh::kCount); ++m) {
    part_mesh_[m] = mesh_file(part_mesh_path(part_mesh_file(static_cast<PartMesh>(m))));
  }
  box_ = mesh_file(part_mesh_path("box.obj"));
  sphere_ = mesh_file(part_mesh_path("sphere.obj"));
  arrow_ = mesh_file(part_mesh_path("arrow.obj"));
  ground_ = add_mesh_(ground_quad());

  for (const PartSettings& p : settings.parts) {
    user_part_mesh_.push_back(mesh_file(resolve_scene_path(p.mesh_file, settings.scene_dir)));
    if (!p.joint_column.empty() && !trajectory.has(p.joint_column)) {
      throw InputError("render.parts['" + p.name + "'].joint_column: the trajectory has no column '" +
                       p.joint_column + "'");
    }
  }
  part_order_ = part_evaluation_order(settings.parts);
  part_attach_.resize(settings.parts.size());
  for (size_t i = 0; i < settings.parts.size(); ++i) {
    const std::string& column = settings.parts[i].attach_column;
    if (column.empty()) continue;
    if (!trajectory.has(column)) {
      throw InputError("render.parts['" + settings.parts[i].name + "']: the trajectory has no column '" + column + "'");
    }
    const std::vector<double>& attached = trajectory.table().column(column);
    const auto first = std::find_if(attached.begin(), attached.end(), [](double v) { return v >= 0.5; });
    if (first == attached.end()) continue;
    Attach& a = part_attach_[i];
    a.t_s = trajectory.table().column("t")[static_cast<size_t>(first - attached.begin())];
    a.world_from_part = world_from_parts(a.t_s, world_from_body_at(trajectory.at(a.t_s)))[i];
  }
  for (const Obstacle& w : settings.world) {
    world_mesh_.push_back(w.shape == WorldShape::kMesh ? mesh_file(resolve_scene_path(w.mesh_file, settings.scene_dir)) : box_);
    bounds_.extend(w.position_m - 0.5 * w.size_m);
    bounds_.extend(w.position_m + 0.5 * w.size_m);
  }

  // Trail and reference tubes, thick enough to read from the back of a lecture hall.
  const auto& path = trajectory.path_m();
  for (const auto& p : path) bounds_.extend(p);
  const auto reference = trajectory.reference_path_m();
  for (const auto& p : reference) bounds_.extend(p);
  waypoints_m_ = trajectory.waypoints_m();
  world_axes_m_ = settings.world_axes_position_m.value_or(beside_the_flight(settings, path, model_.radius_m));
  if (bounds_.isEmpty()) bounds_.extend(Eigen::Vector3d::Zero());
  const double extent_m = bounds_.diagonal().norm();
  bounds_.extend(bounds_.min() - Eigen::Vector3d::Constant(model_.radius_m + (settings.parts.empty() ? 0.0 : 1.0)));
  bounds_.extend(bounds_.max() + Eigen::Vector3d::Constant(model_.radius_m + (settings.parts.empty() ? 0.0 : 1.0)));
  trail_radius_m_ = settings.trail_radius_m.value_or(default_trail_radius_m(extent_m, model_.radius_m));
  times_s_ = trajectory.table().column("t");
  // Points every few radii, more apart where the path runs straight: within a fifth of the radius of it
  // (smooth at any viewing distance) in few triangles (each costs, multisampled, on a CPU rasteriser).
  const double spacing_m = 3.0 * trail_radius_m_, max_spacing_m = 12.0 * trail_radius_m_;
  const double tolerance_m = 0.2 * trail_radius_m_;
  decimate_path(path, times_s_, spacing_m, trail_points_, trail_times_s_, max_spacing_m, tolerance_m);
  if (trail_points_.size() >= 2) {
    trail_ = add_mesh_(make_tube(trail_points_, static_cast<float>(trail_radius_m_), kTubeSides));
  }
  if (reference.size() >= 2) {
    std::vector<double> ref_times;
    decimate_path(reference, std::vector<double>(times_s_.begin(), times_s_.begin() + long(reference.size())),
                  spacing_m, reference_points_, ref_times, max_spacing_m, tolerance_m);
    if (reference_points_.size() >= 2) {
      reference_ = add_mesh_(make_tube(reference_points_, static_cast<float>(0.5 * trail_radius_m_), kTubeSides));
    }
  }

  // Propeller angles: trapezoidal integral of each rotor speed column over the table.
  frame_dt_s_ = settings.playback_speed / settings.fps;
  fps_ = settings.fps;
  speed_segments_ = settings.speed_segments;
  have_wind_ = trajectory.has("wind_x") && trajectory.has("wind_y") && trajectory.has("wind_z");
  have_rotor_speeds_ = !airframe.rotors.empty();
  for (size_t i = 0; i < airframe.rotors.size(); ++i) {
    have_rotor_speeds_ = have_rotor_speeds_ && trajectory.has("w" + std::to_string(i + 1));
  }
  if (have_rotor_speeds_) {
    for (size_t i = 0; i < airframe.rotors.size(); ++i) {
      const auto& w = trajectory.table().column("w" + std::to_string(i + 1));
      std::vector<double> angle(w.size(), 0.0);
      for (size_t k = 1; k < w.size(); ++k) angle[k] = angle[k - 1] + 0.5 * (w[k] + w[k - 1]) * (times_s_[k] - times_s_[k - 1]);
      rotor_angle_.push_back(std::move(angle));
    }
  }
}

std::vector<std::pair<size_t, size_t>> DrawScene::trail_runs(double t_s, const Eigen::Vector3d& airframe_m) const {
  const auto kept = static_cast<size_t>(std::upper_bound(trail_times_s_.begin(), trail_times_s_.end(), t_s) - trail_times_s_.begin());
  const double clear_m = kTrailClearance * model_.radius_m + trail_radius_m_;
  const auto clear = [&](size_t i) { return (trail_points_[i].cast<double>() - airframe_m).norm() >= clear_m; };
  std::vector<std::pair<size_t, size_t>> runs;  // segment i joins points i and i + 1
  bool was_clear = kept > 0 && clear(0);
  for (size_t i = 0; i + 1 < kept; ++i) {
    const bool next_clear = clear(i + 1);
    if (was_clear && next_clear) {
      if (!runs.empty() && runs.back().second == i) {
        ++runs.back().second;
      } else {
        runs.emplace_back(i, i + 1);
      }
    }
    was_clear = next_clear;
  }
  return runs;
}

Eigen::AlignedBox3f DrawScene::trail_bounds(int from_index_count, int to_index_count) const {
  if (trail_points_.empty() || to_index_count <= from_index_count) return Eigen::AlignedBox3f();
  const auto last = static_cast<size_t>(trail_points_.size() - 1);
  const size_t first = std::min(last, static_cast<size_t>(std::max(0, from_index_count) / kIndicesPerSegment));
  const size_t end = std::min(last, static_cast<size_t>((to_index_count + kIndicesPerSegment - 1) / kIndicesPerSegment));
  return rings_box(trail_points_, first, end);
}

std::vector<Eigen::AlignedBox3f> DrawScene::tube_boxes(int mesh, int index_count, int segments) const {
  const std::vector<Eigen::Vector3f>* points = mesh < 0 ? nullptr : mesh == trail_ ? &trail_points_ : mesh == reference_ ? &reference_points_ : nullptr;
  std::vector<Eigen::AlignedBox3f> boxes;
  if (!points || points->size() < 2 || segments < 1) return boxes;
  const size_t all = points->size() - 1;  // segments in the tube
  const size_t drawn =
      index_count < 0 ? all : std::min(all, static_cast<size_t>((index_count + kIndicesPerSegment - 1) / kIndicesPerSegment));
  for (size_t first = 0; first < drawn; first += static_cast<size_t>(segments)) {
    boxes.push_back(rings_box(*points, first, std::min(drawn, first + static_cast<size_t>(segments))));
  }
  return boxes;
}

// Segment i (kIndicesPerSegment indices) joins rings i and i + 1, each within the radius of its point: the
// box of points first..last, grown by the trail's radius (the reference tube's is half of it).
Eigen::AlignedBox3f DrawScene::rings_box(const std::vector<Eigen::Vector3f>& points, size_t first, size_t last) const {
  Eigen::AlignedBox3f box;
  for (size_t i = first; i <= last; ++i) box.extend(points[i]);
  const auto r = static_cast<float>(1.01 * trail_radius_m_ + 1e-4);
  box.extend(box.min() - Eigen::Vector3f::Constant(r));
  box.extend(box.max() + Eigen::Vector3f::Constant(r));
  return box;
}

double DrawScene::rotor_angle_rad(size_t rotor, double t_s) const {
  if (!have_rotor_speeds_ || times_s_.empty()) return 0.0;
  const auto& a = rotor_angle_[rotor];
  if (t_s <= times_s_.front()) return a.front();
  if (t_s >= times_s_.back()) return a.back() + trajectory_.at(t_s).rotor_speeds_rad_s[rotor] * (t_s - times_s_.back());
  const size_t k = static_cast<size_t>(std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin());
  const double f = (t_s - times_s_[k - 1]) / (times_s_[k] - times_s_[k - 1]);
  return a[k - 1] + f * (a[k] - a[k - 1]);
}

double DrawScene::rotation_per_frame_rad(size_t rotor, double t_s) const {
  return rotation_per_frame_rad(rotor, trajectory_.at(t_s));
}

double DrawScene::rotation_per_frame_rad(size_t rotor, const PoseSample& pose) const {
  if (!have_rotor_speeds_) return 1e9;  // no speeds logged: assume it flies, draw the disc
  const SpeedSegment* slow = speed_segment_at(speed_segments_, pose.t_s);
  return std::abs(pose.rotor_speeds_rad_s[rotor]) * (slow ? slow->speed / fps_ : frame_dt_s_);
}

void DrawScene::add_airframe(const PoseSample& pose, const Eigen::Affine3d& world_from_body, FrameBatches& out) const {
  for (const PlacedPart& p : model_.parts) {
    const Eigen::Vector3f color = settings_.run_color_rgb ? run_tint(p.color_rgb, *settings_.run_color_rgb) : p.color_rgb;
    batch_for(out.opaque, part_mesh_[static_cast<int>(p.mesh)], true).instances.push_back(
        instance(world_from_body * p.body_from_part, color));
  }
  for (const PropellerPlacement& prop : model_.propellers) {
    const auto rotor = static_cast<size_t>(prop.rotor);
    const bool blurred = rotation_per_frame_rad(rotor, pose) > kDiscThreshold_rad;
    Eigen::Affine3d hub = world_from_body * prop.body_from_hub;
    if (blurred) {
      batch_for(out.blended, part_mesh_[static_cast<int>(PartMesh::kPropDisc)], true).instances.push_back(
          instance(hub, prop.color_rgb, kDiscAlpha));
    } else {
      hub.rotate(propeller_spin_rotation(prop.spin, rotor_angle_rad(rotor, pose.t_s)));
      const PartMesh mesh = prop.spin == Spin::kCW ? PartMesh::kPropCw : PartMesh::kPropCcw;
      batch_for(out.opaque, part_mesh_[static_cast<int>(mesh)], true).instances.push_back(instance(hub, prop.color_rgb));
    }
  }
}

Eigen::Affine3d DrawScene::world_from_body_at(const PoseSample& pose) {
  Eigen::Affine3d world_from_body = Eigen::Affine3d::Identity();
  world_from_body.translate(pose.position_m);
  world_from_body.rotate(pose.attitude);
  return world_from_body;
}

std::vector<Eigen::Affine3d> DrawScene::world_from_parts(double t_s, const Eigen::Affine3d& world_from_body) const {
  const auto& parts = settings_.parts;
  std::vector<double> joints(parts.size(), 0.0);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].joint_column.empty()) joints[i] = trajectory_.value(parts[i].joint_column, t_s);
  }
  std::vector<Eigen::Affine3d> frames = part_frames(parts, part_order_, joints);
  for (Eigen::Affine3d& f : frames) f = world_from_body * f;
  return frames;
}

void DrawScene::add_parts(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const {
  const auto& parts = settings_.parts;
  if (parts.empty()) return;
  const auto frames = world_from_parts(t_s, world_from_body);
  for (size_t i = 0; i < parts.size(); ++i) {
    Eigen::Affine3d m = frames[i];
    if (!parts[i].attach_column.empty() && t_s < part_attach_[i].t_s) {  // still waiting to be picked up
      const Attach& a = part_attach_[i];
      if (!std::isfinite(a.t_s)) continue;
      m = Eigen::Translation3d(parts[i].detached_velocity_m_s * (t_s - a.t_s)) * a.world_from_part;
    }
    m.scale(parts[i].scale);
    batch_for(out.opaque, user_part_mesh_[i], true).instances.push_back(instance(m, parts[i].color_rgb.cast<float>()));
  }
}

void DrawScene::add_markers(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const {
  // World axes at the origin (a metric reference, 1 m unless the scene says), optional body axes on the airframe.
  const Eigen::Vector3f red(0.86f, 0.16f, 0.14f), green(0.18f, 0.70f, 0.22f), blue(0.18f, 0.36f, 0.92f);
  const Eigen::Affine3d origin = Eigen::Affine3d::Identity();
  if (settings_.world_axes) {
    Batch& arrows = batch_for(out.opaque, arrow_, false);
    const double length_m = settings_.world_axes_length_m;
    const Eigen::Affine3d at{Eigen::Translation3d(world_axes_m_)};
    arrows.instances.push_back(instance(arrow_along(at, Eigen::Vector3d::UnitX(), length_m), red));
    arrows.instances.push_back(instance(arrow_along(at, Eigen::Vector3d::UnitY(), length_m), green));
    arrows.instances.push_back(instance(arrow_along(at, Eigen::Vector3d::UnitZ(), length_m), blue));
  }
  if (settings_.body_axes) {
    Batch& arrows = batch_for(out.opaque, arrow_, true);
    const double length_m = 1.6 * model_.radius_m;
    arrows.instances.push_back(instance(arrow_along(world_from_body, Eigen::Vector3d::UnitX(), length_m), red));
    arrows.instances.push_back(instance(arrow_along(world_from_body, Eigen::Vector3d::UnitY(), length_m), green));
    arrows.instances.push_back(instance(arrow_along(world_from_body, Eigen::Vector3d::UnitZ(), length_m), blue));
  }
  if (settings_.trail && trail_ >= 0) {
    const Instance trail = instance(origin, settings_.run_color_rgb ? settings_.run_color_rgb->cast<float>() : Eigen::Vector3f(kTrailColor.head<3>()));
    for (const auto& [first, end] : trail_runs(t_s, world_from_body.translation())) {
      Batch b{trail_, int(end) * kIndicesPerSegment, {trail}};
      b.first_index = int(first) * kIndicesPerSegment;
      out.opaque.push_back(b);
    }
  }
  if (settings_.reference_path) {
    if (reference_ >= 0) out.opaque.push_back({reference_, -1, {instance(origin, kReferenceColor.head<3>())}});
    // Waypoints as flat dots on the ground under each (the reference tube shows their height): a marker at
    // the waypoint itself sat on the airframe whenever it got there.
    Batch& dots = batch_for(out.opaque, sphere_, false);
    const double diameter_m = std::max(0.08, 0.4 * model_.radius_m);
    for (const auto& w : waypoints_m_) {
      Eigen::Affine3d m = Eigen::Affine3d::Identity();
      m.translate(Eigen::Vector3d(w.x(), w.y(), settings_.ground_height_m + 0.002));
      m.scale(Eigen::Vector3d(diameter_m, diameter_m, 0.004));
      dots.instances.push_back(instance(m, kWaypointColor.head<3>()));
    }
  }
}

// Wind: an arrow along the wind whose tip stops short of the airframe on its upwind side, 0.12 m long per
// m/s (a 6 m/s gust: 0.72 m), at most 1.5 m; none below 0.05 m/s.
void DrawScene::add_wind_arrow(double t_s, const Eigen::Vector3d& position_m, FrameBatches& out) const {
  if (!have_wind_) return;
  const Eigen::Vector3d wind_m_s(trajectory_.value("wind_x", t_s), trajectory_.value("wind_y", t_s),
                                 trajectory_.value("wind_z", t_s));
  const double speed_m_s = wind_m_s.norm();
  if (!(speed_m_s > 0.05)) return;
  const Eigen::Vector3d along = wind_m_s / speed_m_s;
  const double length_m = std::min(0.12 * speed_m_s, 1.5);
  Eigen::Affine3d base = Eigen::Affine3d::Identity();
  base.translate(position_m - along * (1.2 * model_.radius_m + length_m));
  batch_for(out.opaque, arrow_, true).instances.push_back(instance(arrow_along(base, along, length_m), kWindColor));
}

// Force arrows: a shaft of fixed thickness (legible at any length) along the force, length scale * |F|.
void DrawScene::add_force_arrows(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const {
  const ForceArrows& f = settings_.forces;
  if (!f.contact && !f.rotors) return;
  Batch& arrows = batch_for(out.opaque, arrow_, true);
  const auto add = [&](const Eigen::Vector3d& from_m, const Eigen::Vector3d& force_N, const Eigen::Vector3f& rgb) {
    const double length_m = f.scale_m_per_N * force_N.norm();
    if (!(length_m > 1e-3)) return;
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    a.translate(from_m);
    a.rotate(rotation_z_to(force_N.normalized()));
    a.scale(Eigen::Vector3d(kArrowWidthScale, kArrowWidthScale, length_m));
    arrows.instances.push_back(instance(a, rgb));
  };
  if (f.contact) {
    for (const ContactMarker& c : f.contact_shapes) {
      const std::string prefix = "c_" + c.name + "_f";
      const Eigen::Vector3d force(trajectory_.value(prefix + "x", t_s), trajectory_.value(prefix + "y", t_s),
                                  trajectory_.value(prefix + "z", t_s));
      add(world_from_body * c.body_point_m, force, Eigen::Vector3f(0.95f, 0.35f, 0.08f));
    }
  }
  if (f.rotors && have_rotor_speeds_) {
    const PoseSample pose = trajectory_.at(t_s);
    for (size_t i = 0; i < rotors_.size(); ++i) {
      const std::string ge = "ge" + std::to_string(i + 1);
      const double ratio = trajectory_.has(ge) ? trajectory_.value(ge, t_s) : 1.0;
      const double w = pose.rotor_speeds_rad_s[i];
      const double thrust_N = ratio * rotors_[i].thrust_factor_N_s2 * w * w;
      add(world_from_body * rotors_[i].position_m, thrust_N * (world_from_body.linear() * rotors_[i].axis),
          Eigen::Vector3f(0.10f, 0.78f, 0.92f));
    }
  }
}

void DrawScene::batches_at(double t_s, const Eigen::Vector3d& eye_m, FrameBatches& out) const {
  out.opaque.clear();
  out.blended.clear();
  const PoseSample pose = trajectory_.at(t_s);
  out.airframe_position_m = pose.position_m;
  const Eigen::Affine3d world_from_body = world_from_body_at(pose);
  if (!settings_.hide_default_airframe) add_airframe(pose, world_from_body, out);
  add_parts(t_s, world_from_body, out);
  for (size_t i = 0; i < settings_.world.size(); ++i) {
    const Obstacle& w = settings_.world[i];
    Eigen::Affine3d m = Eigen::Affine3d::Identity();
    m.translate(w.position_m);
    m.rotate(quaternion_from_roll_pitch_yaw(w.roll_pitch_yaw_rad).toRotationMatrix());
    // A plane is drawn as a slab of size_m whose top face is the plane (the solid lies behind it).
    if (w.shape == WorldShape::kPlane) m.translate(Eigen::Vector3d(0, 0, -0.5 * w.size_m.z()));
    m.scale(w.size_m);
    batch_for(out.opaque, world_mesh_[i], false).instances.push_back(instance(m, w.color_rgb.cast<float>()));
  }
  add_markers(t_s, world_from_body, out);
  add_wind_arrow(t_s, pose.position_m, out);
  add_force_arrows(t_s, world_from_body, out);
  // Ground: a large square under the camera, wider than the fog distance, so its edge is never seen.
  Eigen::Affine3d g = Eigen::Affine3d::Identity();
  g.translate(Eigen::Vector3d(eye_m.x(), eye_m.y(), settings_.ground_height_m));
  g.scale(Eigen::Vector3d(4000.0, 4000.0, 1.0));
  out.ground = {ground_, -1, {instance(g, kGroundColor.head<3>())}};
}

}  // namespace rotorlab
