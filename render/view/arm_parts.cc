#include "render/view/arm_parts.h"

#include <cmath>

#include "core/data_dir.h"
#include "core/rotations.h"
#include "render/view/airframe_model.h"

namespace rotorlab {
namespace {

constexpr double kArmLinkMeshLength_m = 0.40;  // meshes/examples/arm_link.obj
constexpr double kKnobScale = 0.05;             // sphere.obj (radius 0.5 m) -> a 25 mm joint knob
constexpr double kToolScale = 0.06;

// Rotation taking +x onto `direction` (rotation_z_to does it for +z: turn +x onto +z first).
Eigen::Vector3d rpy_x_to(const Eigen::Vector3d& direction) {
  const Eigen::Matrix3d x_to_z = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return roll_pitch_yaw(Eigen::Quaterniond(rotation_z_to(direction.normalized()) * x_to_z));
}

// The payload: a ball of water's density (1000 kg/m^3: 0.15 kg is 66 mm across), centred on its point.
PartSettings payload_part(const ArmConfig& arm) {
  constexpr double kDensity_kg_m3 = 1000.0;
  PartSettings p;
  p.name = "arm_payload";
  p.parent = "arm_" + arm.links.back().name;
  p.position_m = arm.payload.offset_m;
  p.mesh_file = shipped_mesh_path("sphere.obj");
  p.scale = 2.0 * std::cbrt(3.0 * arm.payload.mass_kg / (4.0 * M_PI * kDensity_kg_m3));  // sphere.obj: radius 0.5
  p.color_rgb = Eigen::Vector3d(0.15, 0.45, 0.85);
  p.attach_column = "payload_attached";
  p.detached_velocity_m_s = arm.payload.velocity_m_s;
  return p;
}

}  // namespace

std::vector<PartSettings> arm_parts(const ArmConfig& arm) {
  std::vector<PartSettings> parts;
  for (size_t j = 0; j < arm.links.size(); ++j) {
    const ArmLink& l = arm.links[j];
    PartSettings joint;
    joint.name = "arm_" + l.name;
    joint.parent = j == 0 ? "" : "arm_" + arm.links[j - 1].name;
    joint.position_m = j == 0 ? arm.mount_position_m : arm.links[j - 1].offset_m;
    joint.roll_pitch_yaw_rad = j == 0 ? arm.mount_roll_pitch_yaw_rad : Eigen::Vector3d::Zero();
    joint.joint_column = "q_" + l.name;
    joint.joint_axis = l.axis;
    joint.mesh_file = l.mesh.empty() ? shipped_mesh_path("sphere.obj") : l.mesh;
    joint.scale = l.mesh.empty() ? kKnobScale : 1.0;
    joint.color_rgb = Eigen::Vector3d(0.25, 0.25, 0.28);
    parts.push_back(joint);
    if (l.mesh.empty() && l.offset_m.norm() > 1e-9) {
      PartSettings link;
      link.name = joint.name + "_link";
      link.parent = joint.name;
      link.roll_pitch_yaw_rad = rpy_x_to(l.offset_m);
      link.mesh_file = shipped_mesh_path("examples/arm_link.obj");
      link.scale = l.offset_m.norm() / kArmLinkMeshLength_m;
      link.color_rgb = Eigen::Vector3d(0.92, 0.55, 0.12);
      parts.push_back(link);
    }
  }
  if (!arm.links.empty()) {
    PartSettings tool;
    tool.name = "arm_end_effector";
    tool.parent = "arm_" + arm.links.back().name;
    tool.position_m = arm.links.back().offset_m;
    tool.mesh_file = shipped_mesh_path("sphere.obj");
    tool.scale = kToolScale;
    tool.color_rgb = Eigen::Vector3d(0.85, 0.12, 0.10);
    parts.push_back(tool);
  }
  if (arm.present() && arm.payload.present()) parts.push_back(payload_part(arm));
  return parts;
}

}  // namespace rotorlab
