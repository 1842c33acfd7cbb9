#include "sim/contact.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

namespace rotorlab {
namespace {

constexpr Eigen::Index kSlot = 4;  // anchor x, y, z, mode
constexpr double kApart = 0.0, kStick = 1.0, kSlip = 2.0;
// Gear mesh dimensions (meshes/generate_meshes.py, modelled for a 0.25 m arm).
constexpr double kGearReferenceArm_m = 0.25;
constexpr double kSkidHalfLength_m = 0.075, kSkidHalfSpacing_m = 0.055, kSkidCentreDepth_m = 0.088;
constexpr double kSkidRadius_m = 0.005;
constexpr double kMotorRadius_m = 0.0125, kBodyRadius_m = 0.040;
constexpr double kStandingGroupM = 0.01;  // shapes this close to the lowest one stand on a floor together

}  // namespace

struct Contact::Touch {
  size_t point = 0, surface = 0;
  Eigen::Vector3d point_m;   // on the surface, world frame
  Eigen::Vector3d normal;    // outward, world frame
  Eigen::Vector3d tangential_velocity_m_s;
  double penetration_rate_m_s;
  double normal_force_N;
};

std::vector<ContactShape> airframe_shapes(const Airframe& airframe, const ContactShape& defaults) {
  // The renderer's scale for the gear (render/airframe_model.cc): mean hub distance over the reference arm.
  double mean_hub_m = 0.0;
  for (const Rotor& r : airframe.rotors) mean_hub_m += r.position_m.head<2>().norm();
  mean_hub_m /= static_cast<double>(airframe.rotors.size());
  const double s = std::clamp(mean_hub_m / kGearReferenceArm_m, 0.1, 20.0);
  std::vector<ContactShape> shapes;
  const auto sphere = [&](const std::string& name, const Eigen::Vector3d& centre_m, double radius_m) {
    ContactShape c = defaults;
    c.name = name;
    c.kind = ContactShape::Kind::kSphere;
    c.from_m = c.to_m = centre_m;
    c.radius_m = radius_m;
    shapes.push_back(c);
  };
  const double xs[] = {1.0, 1.0, -1.0, -1.0}, ys[] = {1.0, -1.0, 1.0, -1.0};
  for (int i = 0; i < 4; ++i) {
    sphere("foot" + std::to_string(i + 1),
           s * Eigen::Vector3d(xs[i] * kSkidHalfLength_m, ys[i] * kSkidHalfSpacing_m, -kSkidCentreDepth_m), s * kSkidRadius_m);
  }
  for (size_t i = 0; i < airframe.rotors.size(); ++i) {
    const Rotor& r = airframe.rotors[i];
    sphere("motor" + std::to_string(i + 1), r.position_m + s * kMotorRadius_m * r.axis, s * kMotorRadius_m);
  }
  sphere("body", Eigen::Vector3d::Zero(), s * kBodyRadius_m);
  return shapes;
}

std::vector<ContactPoint> contact_points(const std::vector<ContactShape>& shapes, double mass_kg) {
  std::vector<ContactPoint> points;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const ContactShape& s = shapes[i];
    points.push_back({s.from_m, s.radius_m, s.stiffness_N_m, s.damping_s_m, 0.0, i});
    if (s.kind == ContactShape::Kind::kCapsule) points.push_back({s.to_m, s.radius_m, s.stiffness_N_m, s.damping_s_m, 0.0, i});
  }
  // Critical tangential damping for one point's share of the mass (what keeps a stuck point from ringing).
  const double share_kg = mass_kg / static_cast<double>(std::max<size_t>(points.size(), 1));
  for (ContactPoint& p : points) p.tangential_damping_N_s_m = 2.0 * std::sqrt(p.stiffness_N_m * share_kg);
  return points;
}

double contact_frequency_rad_s(const std::vector<ContactPoint>& points, double mass_kg,
                               const Eigen::Matrix3d& inertia_kg_m2) {
  const double j_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_kg_m2).eigenvalues().minCoeff();
  double lowest_m = 0.0;
  for (const ContactPoint& p : points) lowest_m = std::min(lowest_m, p.position_m.z() - p.radius_m);
  double group_k = 0.0, group_k_r2 = 0.0, single = 0.0;
  for (const ContactPoint& p : points) {
    const double r2 = p.position_m.squaredNorm();
    single = std::max(single, p.stiffness_N_m * (1.0 / mass_kg + r2 / j_min));
    if (p.position_m.z() - p.radius_m > lowest_m + kStandingGroupM) continue;
    group_k += p.stiffness_N_m;
    group_k_r2 += p.stiffness_N_m * r2;
  }
  return std::sqrt(std::max({single, group_k / mass_kg, group_k_r2 / j_min}));
}

Contact::Contact(ContactConfig config, const World& world, double mass_kg)
    : config_(std::move(config)),
      points_(contact_points(config_.shapes, mass_kg)),
      surfaces_(collision_surfaces(world)) {}

Eigen::Index Contact::discrete_state_size() const {
  return static_cast<Eigen::Index>(points_.size() * surfaces_.size()) * kSlot + 1;
}

bool Contact::touch(const ForceInput& in, const Eigen::Matrix3d& world_from_body, size_t point, size_t surface,
                    Touch& out, bool always_velocity) const {
  const ContactPoint& p = points_[point];
  const Eigen::Vector3d position = StateLayout::position(in.x);
  const Eigen::Vector3d centre = position + world_from_body * p.position_m;
  const double distance = surfaces_[surface].closest(centre, out.normal);
  const double penetration = p.radius_m - distance;
  const bool touching = penetration > 0.0;
  if (!touching && !always_velocity) return false;
  out.point_m = centre - distance * out.normal;
  const Eigen::Vector3d omega_world = world_from_body * StateLayout::body_rates(in.x);
  const Eigen::Vector3d v = StateLayout::velocity(in.x) + omega_world.cross(out.point_m - position);
  out.penetration_rate_m_s = -v.dot(out.normal);
  out.tangential_velocity_m_s = v + out.penetration_rate_m_s * out.normal;
  if (!touching) return false;
  out.normal_force_N = std::max(0.0, p.stiffness_N_m * penetration * (1.0 + p.damping_s_m * out.penetration_rate_m_s));
  return true;
}

// The tangential force of a touch in its friction mode; `clamp` limits a stuck point to mu_s F_n (the
// force the body feels), without it the spring force the stick needs (what decides a slip).
Eigen::Vector3d Contact::friction(const Touch& t, const double* slot, bool clamp) const {
  const ContactPoint& p = points_[t.point];
  const Surface& s = surfaces_[t.surface];
  const double mode = slot ? slot[3] : kApart;
  if (mode == kStick) {
    Eigen::Vector3d stretch = t.point_m - Eigen::Vector3d(slot[0], slot[1], slot[2]);
    stretch -= stretch.dot(t.normal) * t.normal;
    Eigen::Vector3d f = -p.stiffness_N_m * stretch - p.tangential_damping_N_s_m * t.tangential_velocity_m_s;
    const double limit = s.friction_static * t.normal_force_N;
    const double size = f.norm();
    if (clamp && size > limit) f *= limit / size;
    return f;
  }
  // Sliding, or touching since within this step (no mode yet): kinetic Coulomb, smoothed below the stick
  // speed in the latter case so a touchdown does not start with a full-size reversal.
  const double floor_m_s = mode == kSlip ? 1e-6 : config_.stick_speed_m_s;
  const double speed = t.tangential_velocity_m_s.norm();
  return -s.friction * t.normal_force_N / std::max(speed, floor_m_s) * t.tangential_velocity_m_s;
}

template <class Visit>
void Contact::for_each_touch(const ForceInput& in, Visit visit) const {
  const Eigen::Matrix3d world_from_body = StateLayout::quaternion(in.x).toRotationMatrix();
  const double* state = in.state ? in.state->data() : nullptr;
  const size_t n = surfaces_.size();
  for (size_t i = 0; i < points_.size(); ++i) {
    for (size_t j = 0; j < n; ++j) {
      Touch t;
      t.point = i;
      t.surface = j;
      if (!touch(in, world_from_body, i, j, t)) continue;
      visit(t, state ? state + static_cast<Eigen::Index>(i * n + j) * kSlot : nullptr);
    }
  }
}

void Contact::add_forces(const ForceInput& in, ForceAccumulator& acc) const {
  for_each_touch(in, [&](const Touch& t, const double* slot) {
    acc.add_world_force_at(in, t.normal_force_N * t.normal + friction(t, slot, true), t.point_m);
  });
}

void Contact::update_discrete(const ForceInput& in, double /*h_s*/, Eigen::VectorXd& state) const {
  const Eigen::Matrix3d world_from_body = StateLayout::quaternion(in.x).toRotationMatrix();
  const size_t n = surfaces_.size();
  double touchdown_m_s = -1.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    for (size_t j = 0; j < n; ++j) {
      double* slot = state.data() + static_cast<Eigen::Index>(i * n + j) * kSlot;
      Touch t;
      t.point = i;
      t.surface = j;
      if (!touch(in, world_from_body, i, j, t, true)) {
        slot[0] = t.penetration_rate_m_s;  // apart: the approach speed, which a touchdown next step logs
        slot[3] = kApart;
        continue;
      }
      const bool slow = t.tangential_velocity_m_s.norm() < config_.stick_speed_m_s;
      if (slot[3] == kApart) touchdown_m_s = std::max(touchdown_m_s, slot[0]);
      bool stick = slow;
      if (slot[3] == kStick) {
        stick = friction(t, slot, false).norm() <= surfaces_[j].friction_static * t.normal_force_N;
      }
      if (stick && slot[3] == kStick) continue;  // keeps its anchor
      slot[0] = t.point_m.x();
      slot[1] = t.point_m.y();
      slot[2] = t.point_m.z();
      slot[3] = stick ? kStick : kSlip;
    }
  }
  if (touchdown_m_s >= 0.0) state[state.size() - 1] = touchdown_m_s;
}

std::vector<Channel> Contact::channels() const {
  std::vector<Channel> channels;
  for (const ContactShape& s : config_.shapes) {
    for (const char* axis : {"fx", "fy", "fz"}) {
      channels.push_back({"c_" + s.name + "_" + axis, "N", ChannelKind::kForce, "contact"});
    }
    channels.push_back({"c_" + s.name + "_on", "", ChannelKind::kScalar, "contact"});
  }
  channels.push_back({"touchdown_speed", "m/s", ChannelKind::kVelocity, "contact"});
  return channels;
}

void Contact::log(const ForceInput& in, Eigen::Ref<Eigen::VectorXd> values) const {
  for_each_touch(in, [&](const Touch& t, const double* slot) {
    const auto base = static_cast<Eigen::Index>(points_[t.point].shape) * 4;
    values.segment<3>(base) += t.normal_force_N * t.normal + friction(t, slot, true);
    values[base + 3] = 1.0;
  });
  if (in.state) values[values.size() - 1] = (*in.state)[in.state->size() - 1];
}

}  // namespace rotorlab
