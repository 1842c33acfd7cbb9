#pragma once
// How a reference moves between waypoints (the vehicle's, sim/reference/reference.h, and the arm's joints,
// sim/reference/arm_reference.h), and the progress s along one segment with its time derivatives.
namespace rotorlab {

enum class Interpolation { kStep, kLinear, kMinimumJerk };

struct SegmentProgress {
  double s = 0.0;    // 0 at the segment's start, 1 at its end
  double ds = 0.0;   // ds/dt [1/s]
  double dds = 0.0;  // d2s/dt2 [1/s^2]
  double d3s = 0.0;  // d3s/dt3 [1/s^3] (the geometric controller's feed-forward uses jerk and snap)
  double d4s = 0.0;  // d4s/dt4 [1/s^4]
};

// Linear: s = tau; minimum jerk: s = 10 tau^3 - 15 tau^4 + 6 tau^5 (zero rate and acceleration at both
// ends); tau = (t - t_i) / duration_s in [0, 1]. Not for kStep (which holds the segment's start).
inline SegmentProgress segment_progress(Interpolation kind, double tau, double duration_s) {
  SegmentProgress p{tau, 1.0 / duration_s, 0.0, 0.0, 0.0};
  if (kind == Interpolation::kMinimumJerk) {
    const double t2 = tau * tau, t3 = t2 * tau;
    p.s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
    p.ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / duration_s;
    p.dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (duration_s * duration_s);
    p.d3s = 60.0 * (1.0 - 6.0 * tau + 6.0 * t2) / (duration_s * duration_s * duration_s);
    p.d4s = 360.0 * (2.0 * tau - 1.0) / (duration_s * duration_s * duration_s * duration_s);
  }
  return p;
}

}  // namespace rotorlab
