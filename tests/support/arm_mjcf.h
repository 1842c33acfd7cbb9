#pragma once
// A vehicle and its arm as MuJoCo MJCF (the oracle test and the arm benchmark): a free base (CoG at its
// origin), one hinge body per link, six site actuators giving the body-frame wrench at the CoG
// (ctrl[0..2] force, ctrl[3..5] torque) and one motor per joint (ctrl[6..]). No contact, no damping, no
// armature: only what sim/dynamics/multibody.h models. RK4 at step h.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <sstream>
#include <string>

#include "sim/model/arm.h"

namespace rotorlab::test {

inline std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << v.x() << ' ' << v.y() << ' ' << v.z();
  return out.str();
}

inline std::string quat(const Eigen::Quaterniond& q) {
  std::ostringstream out;
  out.precision(17);
  out << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return out.str();
}

// <inertial>'s attributes for an inertia tensor about the CoM: principal moments (diaginertia) and the
// principal frame (quat). MuJoCo's own fullinertia decomposition is iterative and only good to ~1e-7
// relative, which alone moves the joints by ~1e-5 rad in 2 s; Eigen's solver is exact to rounding.
inline std::string inertia_attributes(const Eigen::Matrix3d& I) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) *= -1.0;  // a rotation, not a reflection
  std::ostringstream out;
  out.precision(17);
  out << "quat=\"" << quat(Eigen::Quaterniond(axes)) << "\" diaginertia=\"" << eig.eigenvalues().x() << ' '
      << eig.eigenvalues().y() << ' ' << eig.eigenvalues().z() << "\"";
  return out.str();
}

// The vehicle and arm as MJCF: a free base (CoG at its origin), one hinge body per link, six site
// actuators giving the body-frame wrench at the CoG and one motor per joint. No contact, no damping, no
// armature: only what sim/dynamics/multibody.h models. With a payload (arm.payload), the system after its pickup:
// a body "payload" welded to the last link at the payload's offset, a point mass (no inertia of its own).
inline std::string arm_mjcf(const ArmConfig& arm, double base_mass_kg, const Eigen::Matrix3d& base_inertia,
                            double gravity_m_s2, double h) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco>\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"" << h << "\" integrator=\"RK4\" gravity=\"0 0 " << -gravity_m_s2 << "\">\n"
    << "  <flag contact=\"disable\"/>\n</option>\n<worldbody>\n"
    << "<body name=\"base\">\n<joint type=\"free\"/>\n"
    << "<inertial pos=\"0 0 0\" mass=\"" << base_mass_kg << "\" "
    << inertia_attributes(base_inertia) << "/>\n<site name=\"cog\" pos=\"0 0 0\"/>\n";
  const Eigen::Vector3d& rpy = arm.mount_roll_pitch_yaw_rad;
  const Eigen::Quaterniond mount(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  for (size_t j = 0; j < arm.links.size(); ++j) {
    const ArmLink& l = arm.links[j];
    const Eigen::Vector3d pos = j == 0 ? arm.mount_position_m : arm.links[j - 1].offset_m;
    const Eigen::Quaterniond q = j == 0 ? mount : Eigen::Quaterniond::Identity();
    x << "<body name=\"" << l.name << "\" pos=\"" << vec(pos) << "\" quat=\"" << quat(q) << "\">\n"
      << "<joint name=\"" << l.name << "\" type=\"hinge\" axis=\"" << vec(l.axis) << "\"/>\n"
      << "<inertial pos=\"" << vec(l.com_m) << "\" mass=\"" << l.mass_kg << "\" "
      << inertia_attributes(l.inertia_kg_m2) << "/>\n";
  }
  if (arm.payload.present()) {
    x << "<body name=\"payload\" pos=\"" << vec(arm.payload.offset_m) << "\">\n<inertial pos=\"0 0 0\" mass=\""
      << arm.payload.mass_kg << "\" diaginertia=\"0 0 0\"/>\n</body>\n";
  }
  for (size_t j = 0; j < arm.links.size(); ++j) x << "</body>\n";
  x << "</body>\n</worldbody>\n<actuator>\n";
  const char* gears[6] = {"1 0 0 0 0 0", "0 1 0 0 0 0", "0 0 1 0 0 0", "0 0 0 1 0 0", "0 0 0 0 1 0", "0 0 0 0 0 1"};
  for (const char* g : gears) x << "<motor site=\"cog\" gear=\"" << g << "\"/>\n";
  for (const ArmLink& l : arm.links) x << "<motor joint=\"" << l.name << "\" gear=\"1\"/>\n";
  x << "</actuator>\n</mujoco>\n";
  return x.str();
}

}  // namespace rotorlab::test
