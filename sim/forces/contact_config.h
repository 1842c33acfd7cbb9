#pragma once
// What a scene asks of the contact element (sim/forces/contact.h): the shapes on the vehicle and their material.
// Apart from the element so the scene (sim/spec/scene.h) carries it without the element's code.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorlab {

struct ContactShape {
  enum class Kind { kSphere, kCapsule };
  std::string name;  // CSV channels c_<name>_fx, _fy, _fz, _on
  Kind kind = Kind::kSphere;
  Eigen::Vector3d from_m = Eigen::Vector3d::Zero();  // body frame: the sphere's centre, a capsule's first end
  Eigen::Vector3d to_m = Eigen::Vector3d::Zero();    // a capsule's second end
  double radius_m = 0.005;
  double stiffness_N_m = 5000.0;  // k per end sphere
  double damping_s_m = 50.0;      // Hunt-Crossley d [s/m]: a lossy foot, e = 0.1 at a 0.2 m/s touchdown
  // A capsule that rolls about its own axis (a cleaning roller): friction acts only along the axis, and
  // the element logs its roll angle c_<name>_roll (rad), the contact speed across the axis over r.
  bool rolls = false;
};

struct ContactConfig {
  bool enabled = false;
  std::vector<ContactShape> shapes;
  double stick_speed_m_s = 0.01;  // below this tangential speed a sliding point sticks
};

}  // namespace rotorlab
