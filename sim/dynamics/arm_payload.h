#pragma once
// Payload pickup (`arm.payload`, sim/model/arm.h): a point mass m joins the arm's last link at the point p
// (that link's frame) in an impulsive, perfectly inelastic attach. The configuration q does not jump; the
// generalised velocity nu = [w; v_b; qd] (sim/dynamics/multibody.h's order and base coordinates) does, so that
// the generalised momentum of the tree and the payload together is conserved:
//   H_after(q) nu+ = H_before(q) nu- + J_p(q)^T m R^T v_p,
// H the joint-space inertia of the tree without and with the payload, J_p the Jacobian of the point
// (its velocity in base coordinates is J_p nu), v_p the payload's world velocity just before (its
// support's). Kinetic energy is lost, as in any plastic impact:
//   dT = 1/2 u^T (J_p H_before^-1 J_p^T + 1/m)^-1 u,   u = J_p nu- - R^T v_p (the closing velocity).
// After the attach the tree is the same tree whose last link carries the point mass too (parallel axes):
//   m' = m_l + m,  c' = (m_l c_l + m p) / m',
//   I' = I_l + m_l (|d_l|^2 1 - d_l d_l^T) + m (|d_p|^2 1 - d_p d_p^T),  d_l = c_l - c', d_p = p - c'.
// Built through Multibody's public constructor from the modified links.
#include <Eigen/Core>
#include <vector>

#include "sim/dynamics/multibody.h"
#include "sim/model/arm.h"

namespace rotorlab {

// The links with `payload` merged into the last one (as above). Unchanged without a payload.
std::vector<MultibodyLink> links_with_payload(std::vector<MultibodyLink> links, const ArmPayload& payload);

// Jacobian of a point fixed in link `link` (point_m in that link's frame): its velocity, in base
// coordinates, is J nu for nu = [w; v_b; qd]. Columns: -[r]x (base rates), 1 (base velocity),
// a_j x (r - o_j) for each joint j on the way from the base to the link (0 for the others), with r the
// point, a_j and o_j joint j's axis and origin, all in base coordinates.
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof>;
PointJacobian point_jacobian(const Multibody& tree, const JointVector& q_rad, size_t link, const Eigen::Vector3d& point_m);

// World position of the payload's point on the last link at s.
Eigen::Vector3d payload_point_m(const Multibody& tree, const MultibodyState& s, const ArmPayload& payload);

// The attach: s's base twist and joint rates replaced by nu+ above (before: the tree without the
// payload, after: with it, from links_with_payload).
void attach_payload(const Multibody& before, const Multibody& after, const ArmPayload& payload, MultibodyState& s);

// When a run picks the payload up: at the start of dynamics step `step` plus `into_s` into it. A
// pickup_s on the step grid (within a billionth of a step: pickup_s / h is rarely an exact integer in
// binary) is taken at that step's start, before its controller tick and log row, which then see the
// state after; one between two grid points splits the step that holds it, the commands held over both
// parts, so the jump happens at pickup_s itself.
struct PickupStep {
  long long step = -1;  // -1: no payload
  double into_s = 0.0;  // 0 <= into_s < step_s
};
PickupStep pickup_step(const ArmPayload& payload, double step_s);

}  // namespace rotorlab
