#pragma once
// Differential flatness of the multirotor: the attitude a reference implies and its body rates and their
// rates. The thrust axis b3 lies along the reference's force per unit mass a + g e3 and the heading follows
// its yaw (b2 = b3 x b1_c/|.|, b1 = b2 x b3, b1_c = [cos yaw, sin yaw, 0], as Lee et al. 2010); W^ = R^T R'
// and W' = (R^T R'')'s skew part, with R' and R'' from the reference's jerk, snap, yaw rate and yaw
// acceleration (analytic, no differencing). Step references (all derivatives 0) give W = W' = 0.
// Feed-forward of the geometric and backstepping controllers.
#include <Eigen/Core>

#include "sim/reference/reference.h"

namespace rotorlab {

struct FlatAttitude {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();        // R_r = [b1 b2 b3]
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();     // W_r: R_r^T R_r' = W_r^
  Eigen::Vector3d body_accel_rad_s2 = Eigen::Vector3d::Zero();    // W_r'
};
// How the heading fixes b1, b2: kLee as above; kZyx keeps b1 in the vertical plane of the heading, so the
// attitude's ZYX yaw is the reference's yaw exactly (b1 = [-sin yaw, cos yaw, 0] x b3/|.|, b2 = b3 x b1), for
// controllers working on Euler angles.
enum class Heading { kLee, kZyx };
FlatAttitude reference_attitude(const ReferenceSample& reference, double gravity_m_s2,
                                Heading heading = Heading::kLee);

// v^ (the cross-product matrix) and the vee of a matrix's skew-symmetric part.
Eigen::Matrix3d hat(const Eigen::Vector3d& v);
Eigen::Vector3d vee(const Eigen::Matrix3d& m);

}  // namespace rotorlab
