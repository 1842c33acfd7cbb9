#include "render/export/flight_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/angles.h"
#include "core/rotations.h"
#include "render/export/gltf_builder.h"
#include "render/view/airframe_model.h"
#include "render/view/draw_scene.h"

namespace rotorlab {
namespace {

const Eigen::Vector3f kGroundRgb{0.80f, 0.80f, 0.77f};  // the renderer's ground
const Eigen::Vector3f kGridRgb{0.50f, 0.50f, 0.48f};
constexpr float kMetallic = 0.1f, kRoughness = 0.6f;
constexpr double kGroundMargin_m = 2.0;  // ground beyond the flight's box, each side
constexpr double kGridLift_m = 0.002;    // the grid just above the ground, so it never flickers into it

// Every mesh the draw list loads, by the id DrawScene gives it and by file.
struct MeshLibrary {
  std::vector<MeshData> meshes;
  std::vector<std::string> names;
  std::map<std::string, int> by_path;
  std::string loading;  // the file DrawScene is loading, named when it adds the mesh
};

// Key times: every speed / fps seconds of trajectory time from start, and the end itself.
std::vector<double> key_times_s(double start_s, double end_s, double step_s) {
  std::vector<double> t;
  const auto n = static_cast<size_t>(std::ceil((end_s - start_s) / step_s - 1e-9));
  for (size_t k = 0; k < n; ++k) t.push_back(start_s + double(k) * step_s);
  t.push_back(end_s);
  return t;
}

Eigen::Quaternionf as_float(const Eigen::Quaterniond& q) { return q.cast<float>(); }

class FlightWriter {
 public:
  FlightWriter(const RenderSettings& settings, const Airframe& airframe, const TrajectorySampler& trajectory)
      : settings_(settings), airframe_(airframe), trajectory_(trajectory), gltf_("rotorlab export") {
    draw_ = std::make_unique<DrawScene>(
        settings, airframe, trajectory,
        [this](const MeshData& m) {
          library_.meshes.push_back(m);
          library_.names.push_back(library_.loading.empty() ? "generated" : library_.loading);
          if (!library_.loading.empty()) library_.by_path.emplace(library_.loading, int(library_.meshes.size()) - 1);
          library_.loading.clear();
          return int(library_.meshes.size()) - 1;
        },
        [this](const std::string& path) {
          library_.loading = path;
          return load_mesh(path);
        });
  }

  FlightExport write(const std::string& title, bool binary) {
    FlightExport out;
    out.start_s = std::isnan(settings_.start_s) ? trajectory_.start_s() : std::max(settings_.start_s, trajectory_.start_s());
    out.end_s = std::isnan(settings_.end_s) ? trajectory_.end_s() : std::min(settings_.end_s, trajectory_.end_s());
    if (!(out.end_s > out.start_s)) out.end_s = out.start_s;
    const double step_s = settings_.playback_speed / settings_.fps;
    keys_ = key_times_s(out.start_s, out.end_s, step_s);
    std::vector<float> animation_s;
    for (double t : keys_) animation_s.push_back(float((t - out.start_s) / settings_.playback_speed));
    out.keys = keys_.size();
    out.duration_s = double(animation_s.back());
    out.spin_scale = spin_scale(max_rotor_speed_rad_s(), step_s);

    world_ = gltf_.add_node("rotorlab_world", -1);
    gltf_.set_rotation(world_, Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2.0, Eigen::Vector3d::UnitX())));
    gltf_.set_key_times(animation_s);
    add_ground();
    add_fixed_batches();
    add_body(out.spin_scale);
    add_force_arrows();
    gltf_.set_asset_extras(extras(title, out));
    out.bytes = gltf_.write(binary);
    return out;
  }

 private:
  double max_rotor_speed_rad_s() const {
    double w = 0.0;
    for (size_t i = 0; i < airframe_.rotors.size(); ++i) {
      const std::string column = "w" + std::to_string(i + 1);
      if (!trajectory_.has(column)) continue;
      for (double v : trajectory_.table().column(column)) w = std::max(w, std::abs(v));
    }
    return w;
  }

  // One glTF mesh per draw-list mesh, prefix and colour.
  int mesh_for(int library_id, int index_count, const Eigen::Vector3f& rgb, float metallic = kMetallic) {
    const auto key = std::make_tuple(library_id, index_count, rgb.x(), rgb.y(), rgb.z(), metallic);
    const auto it = meshes_.find(key);
    if (it != meshes_.end()) return it->second;
    const auto id = static_cast<size_t>(library_id);
    const int mesh = gltf_.add_mesh(library_.names[id], library_.meshes[id], index_count,
                                    gltf_.material(rgb, metallic, kRoughness));
    meshes_.emplace(key, mesh);
    return mesh;
  }

  int mesh_of_file(const std::string& path, const Eigen::Vector3f& rgb, float metallic = kMetallic) {
    return mesh_for(library_.by_path.at(path), -1, rgb, metallic);
  }

  int mesh_node(const std::string& name, int parent, int mesh) {
    const int node = gltf_.add_node(name, parent);
    gltf_.set_mesh(node, mesh);
    return node;
  }

  // A ground square around everything the flight shows, and a 1 m grid on it.
  void add_ground() {
    const Eigen::AlignedBox3d& b = draw_->bounds();
    const Eigen::Vector2d lo = ((b.min().head<2>().array() - kGroundMargin_m).floor()).matrix();
    const Eigen::Vector2d hi = ((b.max().head<2>().array() + kGroundMargin_m).ceil()).matrix();
    const auto z = static_cast<float>(settings_.ground_height_m);
    MeshData quad;
    const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
    for (const auto& c : {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x(), lo.y()), Eigen::Vector2d(hi.x(), hi.y()),
                          Eigen::Vector2d(lo.x(), hi.y())}) {
      quad.add_vertex(Eigen::Vector3f(float(c.x()), float(c.y()), z), up);
    }
    quad.indices = {0, 1, 2, 0, 2, 3};
    mesh_node("ground", world_, gltf_.add_mesh("ground", quad, -1, gltf_.material(kGroundRgb, 0.0f, 0.9f)));
    std::vector<Eigen::Vector3f> lines;
    const auto lift = z + static_cast<float>(kGridLift_m);
    for (double x = lo.x(); x <= hi.x() + 1e-9; x += 1.0) {
      lines.insert(lines.end(), {Eigen::Vector3f(float(x), float(lo.y()), lift), Eigen::Vector3f(float(x), float(hi.y()), lift)});
    }
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += 1.0) {
      lines.insert(lines.end(), {Eigen::Vector3f(float(lo.x()), float(y), lift), Eigen::Vector3f(float(hi.x()), float(y), lift)});
    }
    mesh_node("ground_grid", world_, gltf_.add_lines("ground_grid", lines, gltf_.material(kGridRgb, 0.0f, 1.0f)));
  }

  // What the renderer draws still at the last key: world objects, world axes, waypoints, the reference
  // path and the whole trail.
  void add_fixed_batches() {
    FrameBatches batches;
    draw_->batches_at(keys_.back(), Eigen::Vector3d::Zero(), batches);
    int n = 0;
    bool trail_added = false;  // the whole trail once: the video's gaps near the airframe are not the replay's
    for (const Batch& batch : batches.opaque) {
      if (batch.moving) continue;
      const bool trail = batch.mesh == draw_->trail_mesh();
      if (trail && trail_added) continue;
      trail_added = trail_added || trail;
      const std::string name = trail ? "trail" : library_.names[size_t(batch.mesh)];
      for (const Instance& instance : batch.instances) {
        const Eigen::Vector3f rgb = instance.color_rgba.head<3>();
        const int node = mesh_node(name + "_" + std::to_string(++n), world_, mesh_for(batch.mesh, trail ? -1 : batch.index_count, rgb));
        gltf_.set_transform(node, Eigen::Affine3d(instance.model.cast<double>()));
      }
    }
  }

  void add_body(double spin) {
    const int body = gltf_.add_node("body", world_);
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Quaternionf> attitudes;
    for (double t : keys_) {
      const PoseSample pose = trajectory_.at(t);
      positions.push_back(pose.position_m.cast<float>());
      attitudes.push_back(as_float(pose.attitude));
    }
    gltf_.animate_translation(body, positions);
    gltf_.animate_rotation(body, attitudes);
    if (!settings_.hide_default_airframe) add_airframe(body, spin);
    add_parts(body);
  }

  void add_airframe(int body, double spin) {
    const AirframeModel& model = draw_->airframe_model();
    int n = 0;
    for (const PlacedPart& p : model.parts) {
      const float metallic = p.mesh == PartMesh::kMotor ? 0.6f : kMetallic;
      const std::string file = part_mesh_file(p.mesh);
      const int node = mesh_node(file.substr(0, file.find('.')) + "_" + std::to_string(++n), body,
                                 mesh_of_file(part_mesh_path(file), p.color_rgb, metallic));
      gltf_.set_transform(node, p.body_from_part);
    }
    for (const PropellerPlacement& prop : model.propellers) {
      const std::string name = "rotor_" + std::to_string(prop.rotor + 1);
      const int hub = gltf_.add_node(name, body);
      gltf_.set_transform(hub, prop.body_from_hub);
      const PartMesh mesh = prop.spin == Spin::kCW ? PartMesh::kPropCw : PartMesh::kPropCcw;
      const int spinning = mesh_node(name + "_spin", hub, mesh_of_file(part_mesh_path(part_mesh_file(mesh)), prop.color_rgb));
      std::vector<Eigen::Quaternionf> turns;
      for (double t : keys_) {
        const double angle_rad = spin * draw_->rotor_angle_rad(size_t(prop.rotor), t);
        turns.push_back(as_float(Eigen::Quaterniond(propeller_spin_rotation(prop.spin, angle_rad))));
      }
      gltf_.animate_rotation(spinning, turns);
    }
  }

  // Force arrows as the renderer draws them (render.forces): its 1 m arrow mesh along each contact shape's
  // force and each rotor's thrust (C_T w^2, times geN where logged), scale_m_per_N metres per newton long.
  void add_force_arrows() {
    const ForceArrows& f = settings_.forces;
    if (f.contact) {
      for (const ContactMarker& c : f.contact_shapes) {
        const std::string prefix = "c_" + c.name + "_f";
        add_force_arrow("force_" + c.name, Eigen::Vector3f(0.95f, 0.35f, 0.08f), [&](double t, const Eigen::Affine3d& body) {
          const Eigen::Vector3d force_N(trajectory_.value(prefix + "x", t), trajectory_.value(prefix + "y", t),
                                        trajectory_.value(prefix + "z", t));
          return std::make_pair(Eigen::Vector3d(body * c.body_point_m), force_N);
        });
      }
    }
    if (!f.rotors) return;
    for (size_t i = 0; i < airframe_.rotors.size(); ++i) {
      const Rotor& r = airframe_.rotors[i];
      const std::string w = "w" + std::to_string(i + 1), ge = "ge" + std::to_string(i + 1);
      if (!trajectory_.has(w)) continue;
      add_force_arrow("thrust_" + std::to_string(i + 1), Eigen::Vector3f(0.10f, 0.78f, 0.92f), [&](double t, const Eigen::Affine3d& body) {
        const double ratio = trajectory_.has(ge) ? trajectory_.value(ge, t) : 1.0, speed = trajectory_.value(w, t);
        const double thrust_N = ratio * r.thrust_factor_N_s2 * speed * speed;
        return std::make_pair(Eigen::Vector3d(body * r.position_m), Eigen::Vector3d(thrust_N * (body.linear() * r.axis)));
      });
    }
  }

  // One arrow node in the world: at the point, turned onto the force, its length on the scale channel (a
  // vanishing force keeps the last direction and shrinks the arrow to nothing).
  template <typename PointAndForce>
  void add_force_arrow(const std::string& name, const Eigen::Vector3f& rgb, const PointAndForce& at) {
    constexpr double kWidthScale = 0.3, kShortest_m = 1e-4;  // the renderer's shaft width; glTF needs a non-zero scale
    const int node = mesh_node(name, world_, mesh_of_file(part_mesh_path("arrow.obj"), rgb));
    std::vector<Eigen::Vector3f> positions, scales;
    std::vector<Eigen::Quaternionf> turns;
    Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
    for (double t : keys_) {
      const std::pair<Eigen::Vector3d, Eigen::Vector3d> acting = at(t, world_from_body(t));
      const Eigen::Vector3d& point_m = acting.first;
      const Eigen::Vector3d& force_N = acting.second;
      const double length_m = settings_.forces.scale_m_per_N * force_N.norm();
      if (length_m > 1e-3) turn = Eigen::Quaterniond(rotation_z_to(force_N.normalized()));
      positions.push_back(point_m.cast<float>());
      turns.push_back(as_float(turn));
      const double shown_m = length_m > 1e-3 ? length_m : kShortest_m;
      const double width = length_m > 1e-3 ? kWidthScale : kShortest_m;
      scales.push_back(Eigen::Vector3f(float(width), float(width), float(shown_m)));
    }
    gltf_.animate_translation(node, positions);
    gltf_.animate_rotation(node, turns);
    gltf_.animate_scale(node, scales);
  }

  // The scene's parts on their joints, as part_frames places them; a part that joins during the run (the
  // arm's payload) is a world node that waits where it is picked up, as the renderer draws it.
  void add_parts(int body) {
    const auto& parts = settings_.parts;
    if (parts.empty()) return;
    const std::vector<size_t> order = part_evaluation_order(parts);
    std::map<std::string, int> node_of;
    std::vector<std::vector<Eigen::Affine3d>> frames;  // [key][part], body frame
    for (double t : keys_) {
      std::vector<double> joints(parts.size(), 0.0);
      for (size_t i = 0; i < parts.size(); ++i) {
        if (!parts[i].joint_column.empty()) joints[i] = trajectory_.value(parts[i].joint_column, t);
      }
      frames.push_back(part_frames(parts, order, joints));
    }
    for (size_t i : order) {
      const PartSettings& p = parts[i];
      const bool joins = !p.attach_column.empty();
      const int parent = joins ? world_ : p.parent.empty() ? body : node_of.at(p.parent);
      const int node = gltf_.add_node(p.name, parent);
      node_of[p.name] = node;
      if (joins) {
        animate_joining_part(node, i, frames);
      } else {
        animate_part(node, p);
      }
      const int mesh = mesh_node(p.name + "_mesh", node,
                                 mesh_of_file(resolve_scene_path(p.mesh_file, settings_.scene_dir), p.color_rgb.cast<float>()));
      gltf_.set_scale(mesh, Eigen::Vector3d::Constant(p.scale));
    }
  }

  // Translation fixed in the parent frame; rotation the fixed one times the joint's.
  void animate_part(int node, const PartSettings& p) {
    gltf_.set_translation(node, p.position_m);
    const Eigen::Quaterniond fixed = quaternion_from_roll_pitch_yaw(p.roll_pitch_yaw_rad);
    if (p.joint_column.empty()) {
      gltf_.set_rotation(node, fixed);
      return;
    }
    std::vector<Eigen::Quaternionf> turns;
    for (double t : keys_) {
      const double q_rad = trajectory_.value(p.joint_column, t);
      turns.push_back(as_float(fixed * Eigen::Quaterniond(Eigen::AngleAxisd(q_rad, p.joint_axis.normalized()))));
    }
    gltf_.animate_rotation(node, turns);
  }

  void animate_joining_part(int node, size_t i, const std::vector<std::vector<Eigen::Affine3d>>& frames) {
    const PartSettings& p = settings_.parts[i];
    const std::vector<double>& attached = trajectory_.table().column(p.attach_column);
    const auto first = std::find_if(attached.begin(), attached.end(), [](double v) { return v >= 0.5; });
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Quaternionf> attitudes;
    if (first == attached.end()) {  // never picked up: not drawn, as the renderer does
      gltf_.set_scale(node, Eigen::Vector3d::Constant(1e-6));
      return;
    }
    const double joins_s = trajectory_.table().column("t")[size_t(first - attached.begin())];
    const std::vector<double> joins_joints = joint_values(joins_s);
    const Eigen::Affine3d at_join =
        world_from_body(joins_s) * part_frames(settings_.parts, part_evaluation_order(settings_.parts), joins_joints)[i];
    for (size_t k = 0; k < keys_.size(); ++k) {
      const double t = keys_[k];
      const Eigen::Affine3d m = t >= joins_s ? world_from_body(t) * frames[k][i]
                                             : Eigen::Translation3d(p.detached_velocity_m_s * (t - joins_s)) * at_join;
      positions.push_back(m.translation().cast<float>());
      attitudes.push_back(as_float(Eigen::Quaterniond(m.linear())));
    }
    gltf_.animate_translation(node, positions);
    gltf_.animate_rotation(node, attitudes);
  }

  std::vector<double> joint_values(double t_s) const {
    std::vector<double> joints(settings_.parts.size(), 0.0);
    for (size_t i = 0; i < settings_.parts.size(); ++i) {
      if (!settings_.parts[i].joint_column.empty()) joints[i] = trajectory_.value(settings_.parts[i].joint_column, t_s);
    }
    return joints;
  }

  Eigen::Affine3d world_from_body(double t_s) const {
    const PoseSample pose = trajectory_.at(t_s);
    Eigen::Affine3d m = Eigen::Affine3d::Identity();
    m.translate(pose.position_m);
    m.rotate(pose.attitude);
    return m;
  }

  tinygltf::Value extras(const std::string& title, const FlightExport& out) const {
    tinygltf::Value::Object r;
    r["title"] = tinygltf::Value(title);
    r["start_s"] = tinygltf::Value(out.start_s);
    r["end_s"] = tinygltf::Value(out.end_s);
    r["speed"] = tinygltf::Value(settings_.playback_speed);
    r["fps"] = tinygltf::Value(settings_.fps);
    r["spin_scale"] = tinygltf::Value(out.spin_scale);
    r["world_node"] = tinygltf::Value(std::string("rotorlab_world"));
    r["body_node"] = tinygltf::Value(std::string("body"));
    tinygltf::Value::Object root;
    root["rotorlab"] = tinygltf::Value(r);
    return tinygltf::Value(root);
  }

  const RenderSettings& settings_;
  const Airframe& airframe_;
  const TrajectorySampler& trajectory_;
  GltfBuilder gltf_;
  MeshLibrary library_;
  std::unique_ptr<DrawScene> draw_;
  std::vector<double> keys_;
  int world_ = -1;
  std::map<std::tuple<int, int, float, float, float, float>, int> meshes_;
};

}  // namespace

double spin_scale(double max_rotor_speed_rad_s, double trajectory_s_per_key) {
  const double turn_per_key_rad = std::abs(max_rotor_speed_rad_s) * trajectory_s_per_key;
  return turn_per_key_rad > kMaxSpinPerKey_rad ? kMaxSpinPerKey_rad / turn_per_key_rad : 1.0;
}

FlightExport export_flight(const RenderSettings& settings, const Airframe& airframe, const TrajectorySampler& trajectory,
                           const std::string& title, bool binary) {
  return FlightWriter(settings, airframe, trajectory).write(title, binary);
}

}  // namespace rotorlab
