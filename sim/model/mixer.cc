#include "sim/model/mixer.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace rotorlab {
namespace {

// Largest s in [0, 1] with low <= base + s * dir <= high elementwise, assuming base itself fits.
double largest_fraction(const RotorVector& base, const RotorVector& dir, const RotorVector& low,
                        const RotorVector& high) {
  double s = 1.0;
  for (Eigen::Index i = 0; i < base.size(); ++i) {
    const double v = base[i] + dir[i];
    if (v > high[i] && dir[i] > 0.0) s = std::min(s, (high[i] - base[i]) / dir[i]);
    if (v < low[i] && dir[i] < 0.0) s = std::min(s, (low[i] - base[i]) / dir[i]);
  }
  return std::max(0.0, s);
}

// Interval [k_lo, k_hi] of collective scale k with low <= k * a + r <= high elementwise.
bool collective_interval(const RotorVector& a, const RotorVector& r, const RotorVector& low,
                         const RotorVector& high, double& k_lo, double& k_hi) {
  k_lo = -INFINITY;
  k_hi = INFINITY;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (std::abs(a[i]) < 1e-300) {
      if (r[i] < low[i] || r[i] > high[i]) return false;
      continue;
    }
    double lo = (low[i] - r[i]) / a[i];
    double hi = (high[i] - r[i]) / a[i];
    if (a[i] < 0.0) std::swap(lo, hi);
    k_lo = std::max(k_lo, lo);
    k_hi = std::min(k_hi, hi);
  }
  return k_lo <= k_hi;
}

}  // namespace

MixerMatrix mixer_matrix(const std::vector<Rotor>& rotors) {
  if (rotors.empty() || rotors.size() > static_cast<size_t>(kMaxRotors)) {
    throw InputError("airframe: " + std::to_string(rotors.size()) + " rotors; allowed 1 to " +
                     std::to_string(kMaxRotors));
  }
  MixerMatrix h(6, static_cast<Eigen::Index>(rotors.size()));
  for (size_t i = 0; i < rotors.size(); ++i) {
    const Rotor& r = rotors[i];
    const Eigen::Vector3d force = r.thrust_factor_N_s2 * r.axis;
    const double spin = static_cast<double>(static_cast<int>(r.spin));
    const Eigen::Vector3d torque = r.position_m.cross(force) + spin * r.drag_factor_N_m_s2 * r.axis;
    h.col(static_cast<Eigen::Index>(i)) << force, torque;
  }
  return h;
}

double lift_factor_N_s2(const std::vector<Rotor>& rotors) {
  double lift = 0.0;
  for (const Rotor& r : rotors) lift += r.thrust_factor_N_s2 * r.axis.z();
  return lift;
}

double hover_speed_rad_s(const Airframe& airframe) {
  return std::sqrt(airframe.mass_kg * airframe.gravity_m_s2 / lift_factor_N_s2(airframe.rotors));
}

Mixer::Mixer(const std::vector<Rotor>& rotors) : h_(mixer_matrix(rotors)) {}

InverseMixer::InverseMixer(const std::vector<Rotor>& rotors) : h_(mixer_matrix(rotors)) {
  const Eigen::MatrixXd h = h_;
  const Eigen::MatrixXd h4 = h.bottomRows(4);
  a4_ = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(h4).pseudoInverse();
  a6_ = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(h).pseudoInverse();
  low_sq_.resize(h_.cols());
  high_sq_.resize(h_.cols());
  for (size_t i = 0; i < rotors.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    low_sq_[k] = rotors[i].min_speed_rad_s * rotors[i].min_speed_rad_s;
    high_sq_[k] = rotors[i].max_speed_rad_s * rotors[i].max_speed_rad_s;
  }
}

RotorVector InverseMixer::speeds(double thrust_N, const Eigen::Vector3d& torque_N_m) const {
  const RotorVector thrust_part = a4_.col(0) * thrust_N;
  const RotorVector roll_pitch_part = a4_.col(1) * torque_N_m.x() + a4_.col(2) * torque_N_m.y();
  const RotorVector yaw_part = a4_.col(3) * torque_N_m.z();
  return saturate(thrust_part, roll_pitch_part, RotorVector::Zero(thrust_part.size()), yaw_part);
}

RotorVector InverseMixer::speeds(const Wrench& wrench) const {
  // Priorities as for the 4-vector request, with the sideways force between roll/pitch and yaw: a tilted
  // frame's lateral force moves it slowly, losing thrust or attitude drops or flips it.
  const RotorVector thrust_part = a6_.col(2) * wrench[2];
  const RotorVector roll_pitch_part = a6_.col(3) * wrench[3] + a6_.col(4) * wrench[4];
  const RotorVector lateral_part = a6_.col(0) * wrench[0] + a6_.col(1) * wrench[1];
  const RotorVector yaw_part = a6_.col(5) * wrench[5];
  return saturate(thrust_part, roll_pitch_part, lateral_part, yaw_part);
}

RotorVector InverseMixer::saturate(const RotorVector& thrust_part, const RotorVector& roll_pitch_part,
                                   const RotorVector& lateral_part, const RotorVector& yaw_part) const {
  RotorVector base = thrust_part + roll_pitch_part;
  const bool base_fits = ((base - low_sq_).minCoeff() >= 0.0) && ((high_sq_ - base).minCoeff() >= 0.0);
  if (!base_fits) {
    // Move the collective (scale of the thrust part) as little as possible so roll/pitch fits;
    // failing that, shrink roll/pitch (bisection: only runs while saturated).
    double k_lo = 0.0, k_hi = 0.0;
    double s = 1.0;
    if (!collective_interval(thrust_part, roll_pitch_part, low_sq_, high_sq_, k_lo, k_hi)) {
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        RotorVector r = roll_pitch_part * mid;
        (collective_interval(thrust_part, r, low_sq_, high_sq_, k_lo, k_hi) ? lo : hi) = mid;
      }
      s = lo;
      collective_interval(thrust_part, roll_pitch_part * s, low_sq_, high_sq_, k_lo, k_hi);
    }
    const double k = std::clamp(1.0, k_lo, std::max(k_lo, k_hi));
    base = thrust_part * k + roll_pitch_part * s;
  }
  base += largest_fraction(base, lateral_part, low_sq_, high_sq_) * lateral_part;
  const double yaw_fraction = largest_fraction(base, yaw_part, low_sq_, high_sq_);
  const RotorVector squared = (base + yaw_fraction * yaw_part).cwiseMax(low_sq_).cwiseMin(high_sq_);
  return squared.cwiseSqrt();
}

}  // namespace rotorlab
