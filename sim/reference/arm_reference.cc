#include "sim/reference/arm_reference.h"

#include <utility>

namespace rotorlab {
namespace {

JointVector to_joints(const std::vector<double>& q) {
  JointVector v(static_cast<Eigen::Index>(q.size()));
  for (size_t i = 0; i < q.size(); ++i) v[static_cast<Eigen::Index>(i)] = q[i];
  return v;
}

}  // namespace

ArmReference::ArmReference(ArmReferenceConfig config, const JointVector& initial_q_rad)
    : config_(std::move(config)), joints_(initial_q_rad.size()) {
  if (config_.waypoints.empty()) {
    JointWaypoint hold;
    hold.q_rad.assign(initial_q_rad.data(), initial_q_rad.data() + initial_q_rad.size());
    config_.waypoints.push_back(hold);
  }
}

ArmReferenceSample ArmReference::at(double t_s) const {
  const auto& w = config_.waypoints;
  ArmReferenceSample out;
  out.qd_rad_s = JointVector::Zero(joints_);
  out.qdd_rad_s2 = JointVector::Zero(joints_);
  size_t i = 0;
  while (i + 1 < w.size() && t_s >= w[i + 1].t_s) ++i;
  const JointVector from = to_joints(w[i].q_rad);
  if (i + 1 == w.size() || t_s < w[0].t_s || config_.interpolation == Interpolation::kStep) {
    out.q_rad = from;
    return out;
  }
  const double duration_s = w[i + 1].t_s - w[i].t_s;
  const double tau = (t_s - w[i].t_s) / duration_s;
  const SegmentProgress progress = segment_progress(config_.interpolation, tau, duration_s);
  const double s = progress.s, ds = progress.ds, dds = progress.dds;
  const JointVector dq = to_joints(w[i + 1].q_rad) - from;
  out.q_rad = from + s * dq;
  out.qd_rad_s = ds * dq;
  out.qdd_rad_s2 = dds * dq;
  return out;
}

}  // namespace rotorlab
