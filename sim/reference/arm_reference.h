#pragma once
// The arm's joint references: waypoints {t, q (one angle per joint)} joined like the vehicle's
// (sim/reference/reference.h): step (hold each waypoint), linear, or minimum jerk (s = 10 tau^3 - 15 tau^4 + 6 tau^5,
// zero rate and acceleration at every waypoint). Before the first waypoint the first is held, after the
// last the last. Gives angles, rates and accelerations (the latter feed the predicted reaction wrench).
#include "sim/model/arm.h"

namespace rotorlab {

struct ArmReferenceSample {
  JointVector q_rad;
  JointVector qd_rad_s;
  JointVector qdd_rad_s2;
};

class ArmReference {
 public:
  // `initial_q_rad` is held when the configuration has no waypoints.
  ArmReference(ArmReferenceConfig config, const JointVector& initial_q_rad);
  ArmReferenceSample at(double t_s) const;

 private:
  ArmReferenceConfig config_;
  Eigen::Index joints_;
};

}  // namespace rotorlab
