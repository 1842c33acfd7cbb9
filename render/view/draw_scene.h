#pragma once
// DrawScene: everything the 3D view shows, as mesh batches at time t. It loads the meshes once (handing
// them to `add_mesh`, which returns an id: the renderer's MeshBuffer) and, per frame, only places
// instances: the airframe at the sampled pose with spinning propellers (or blurred discs), scene parts on
// their joints, world objects, axes, waypoints, the flown trail up to t, and the wind as an arrow blowing
// at the airframe when the trajectory has wind_x, wind_y, wind_z. No GL here.
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/mesh/mesh.h"
#include "render/settings/render_settings.h"
#include "render/view/airframe_model.h"
#include "render/view/draw_batch.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {

struct FrameBatches {
  std::vector<Batch> opaque;   // lit meshes (cast and receive shadows)
  Batch ground;                // the ground plane (grid shader)
  std::vector<Batch> blended;  // translucent propeller discs
  Eigen::Vector3d airframe_position_m = Eigen::Vector3d::Zero();
};

class DrawScene {
 public:
  using AddMesh = std::function<int(const MeshData&)>;
  using LoadMesh = std::function<MeshData(const std::string& path)>;  // a mesh file (e.g. a device's cache)
  // The mesh files a scene of these settings reads (the shipped parts, the settings' parts and world
  // meshes), for a device to read ahead (GlDevice's mesh_files).
  static std::vector<std::string> mesh_files(const RenderSettings& settings);
  DrawScene(const RenderSettings& settings, const Airframe& airframe, const TrajectorySampler& trajectory,
            const AddMesh& add_mesh, const LoadMesh& load = load_mesh);

  // Batches at trajectory time t_s; `eye_m` centres the ground plane under the camera.
  void batches_at(double t_s, const Eigen::Vector3d& eye_m, FrameBatches& out) const;

  // Box around the flight, world objects and parts (for the shadow map's extent).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  // Accumulated rotor angle (rad) of rotor i at time t: the integral of w_i from the start.
  double rotor_angle_rad(size_t rotor, double t_s) const;
  // Rotation of rotor i in one output frame (rad): above about 0.6 rad the blades strobe, so a disc is drawn.
  double rotation_per_frame_rad(size_t rotor, double t_s) const;
  const AirframeModel& airframe_model() const { return model_; }
  double trail_radius_m() const { return trail_radius_m_; }
  int trail_mesh() const { return trail_; }  // the trail batch's mesh id (-1: none)
  // Box around the trail tube's triangles between index counts [from, to) of its batch (the segments one
  // frame adds to an earlier one's): the only part of the picture the trail changes.
  Eigen::AlignedBox3f trail_bounds(int from_index_count, int to_index_count) const;
  // Boxes around runs of `segments` consecutive segments of this scene's tube mesh `mesh` (trail or
  // reference path), over its first `index_count` indices (-1: all): where a shadow can fall on the tube,
  // far tighter than the whole tube's bounds. Empty when `mesh` is not one of them.
  std::vector<Eigen::AlignedBox3f> tube_boxes(int mesh, int index_count, int segments) const;
  // Whether `mesh` is this scene's trail or reference tube (closed but for its ends: its back faces are hidden).
  bool is_tube(int mesh) const { return mesh >= 0 && (mesh == trail_ || mesh == reference_); }

  static constexpr double kDiscThreshold_rad = 0.6;
  // The trail is left out within this many airframe radii (centre to propeller tip) of the airframe: the
  // stretch just flown (under it at a take-off, over it in a landing) and an older one it comes back to
  // would otherwise run into the body.
  static constexpr double kTrailClearance = 1.2;
  // The trail's segments drawn at t_s, as runs [first, end) of segment numbers: the flown ones, less every
  // one with an end within the clearance of the airframe at airframe_m (the stretch just flown, and an older
  // one it hovers or lands on again).
  std::vector<std::pair<size_t, size_t>> trail_runs(double t_s, const Eigen::Vector3d& airframe_m) const;

 private:
  // Indices of one tube segment (make_tube: two triangles per side).
  static constexpr int kIndicesPerSegment = 6 * kTubeSides;
  Eigen::AlignedBox3f rings_box(const std::vector<Eigen::Vector3f>& points, size_t first, size_t last) const;
  int mesh_file(const std::string& path);
  double rotation_per_frame_rad(size_t rotor, const PoseSample& pose) const;
  void add_airframe(const PoseSample& pose, const Eigen::Affine3d& world_from_body, FrameBatches& out) const;
  void add_parts(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const;
  std::vector<Eigen::Affine3d> world_from_parts(double t_s, const Eigen::Affine3d& world_from_body) const;
  static Eigen::Affine3d world_from_body_at(const PoseSample& pose);
  void add_markers(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const;
  void add_wind_arrow(double t_s, const Eigen::Vector3d& position_m, FrameBatches& out) const;
  void add_force_arrows(double t_s, const Eigen::Affine3d& world_from_body, FrameBatches& out) const;
  static constexpr double kArrowWidthScale = 0.3;  // the 1 m arrow mesh's shaft radius 25 mm -> 7.5 mm

  const RenderSettings settings_;
  const TrajectorySampler& trajectory_;
  AddMesh add_mesh_;
  LoadMesh load_mesh_;
  AirframeModel model_;
  std::vector<Rotor> rotors_;  // thrust arrows: hub, axis, C_T
  std::map<std::string, int> mesh_by_path_;
  int part_mesh_[static_cast<int>(PartMesh::kCount)] = {};
  int box_ = 0, sphere_ = 0, arrow_ = 0, ground_ = 0, trail_ = -1, reference_ = -1;
  std::vector<int> user_part_mesh_, world_mesh_;
  std::vector<size_t> part_order_;
  struct Attach {  // a part with an attach_column: when it joins, and its world pose then
    double t_s = std::numeric_limits<double>::infinity();  // never: not drawn
    Eigen::Affine3d world_from_part = Eigen::Affine3d::Identity();
  };
  std::vector<Attach> part_attach_;  // one per part
  std::vector<double> trail_times_s_;
  std::vector<Eigen::Vector3f> trail_points_;    // the tube's centre line (one ring of vertices each)
  std::vector<Eigen::Vector3f> reference_points_;  // the reference tube's
  std::vector<Eigen::Vector3d> waypoints_m_;     // found once: each search copies the reference columns
  Eigen::Vector3d world_axes_m_ = Eigen::Vector3d::Zero();  // where the world axes stand
  std::vector<double> times_s_;
  std::vector<std::vector<double>> rotor_angle_;  // [rotor][row]
  bool have_rotor_speeds_ = false;
  bool have_wind_ = false;                        // wind_x, wind_y, wind_z in the trajectory
  double frame_dt_s_ = 1.0 / 30.0;               // trajectory time per frame outside speed segments
  double fps_ = 30.0;
  std::vector<SpeedSegment> speed_segments_;      // inside one, a frame covers segment speed / fps
  double trail_radius_m_ = 0.02;
  Eigen::AlignedBox3d bounds_;
};

// The trail tube's radius when the scene gives none: from the flight's size (its bounding box diagonal)
// and the airframe's radius, so it reads as a line beside the airframe.
double default_trail_radius_m(double extent_m, double airframe_radius_m);

// Resolves a mesh path of the scene: absolute as is, else relative to the scene directory.
std::string resolve_scene_path(const std::string& path, const std::string& scene_dir);

}  // namespace rotorlab
