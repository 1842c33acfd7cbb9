#include "sim/reference/flat_reference.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rotorlab {
namespace {

// A vector with its first two time derivatives.
struct Curve {
  Eigen::Vector3d v, d1, d2;
};

// u/|u| and its derivatives: with l = |u|, n = u/l:  l' = n.u',  n' = (u' - n l')/l,
// l'' = n'.u' + n.u'',  n'' = (u'' - 2 n' l' - n l'')/l  (from u = n l differentiated twice).
Curve normalized(const Curve& u) {
  const double l = u.v.norm();
  Curve n;
  n.v = u.v / l;
  const double l1 = n.v.dot(u.d1);
  n.d1 = (u.d1 - n.v * l1) / l;
  const double l2 = n.d1.dot(u.d1) + n.v.dot(u.d2);
  n.d2 = (u.d2 - 2.0 * n.d1 * l1 - n.v * l2) / l;
  return n;
}

Curve cross(const Curve& a, const Curve& b) {
  return {a.v.cross(b.v), a.d1.cross(b.v) + a.v.cross(b.d1),
          a.d2.cross(b.v) + 2.0 * a.d1.cross(b.d1) + a.v.cross(b.d2)};
}

}  // namespace

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

FlatAttitude reference_attitude(const ReferenceSample& ref, double gravity_m_s2, Heading heading) {
  // b3 along the reference's force per unit mass a + g e3 (derivatives: jerk, snap).
  const Curve b3 = normalized({ref.acceleration_m_s2 + Eigen::Vector3d(0.0, 0.0, gravity_m_s2), ref.jerk_m_s3,
                               ref.snap_m_s4});
  const double c = std::cos(ref.yaw_rad), s = std::sin(ref.yaw_rad);
  const double w = ref.yaw_rate_rad_s, dw = ref.yaw_acceleration_rad_s2;
  const Eigen::Vector3d along(c, s, 0.0), left(-s, c, 0.0);
  Curve b1, b2;
  if (heading == Heading::kLee) {  // b1_c = along, b2 = b3 x b1_c/|.|, b1 = b2 x b3
    const Curve b1c{along, w * left, dw * left - w * w * along};
    b2 = normalized(cross(b3, b1c));
    b1 = cross(b2, b3);
  } else {  // ZYX: b1 stays in the vertical plane of the heading, b1 = left x b3/|.|, b2 = b3 x b1
    const Curve y_c{left, -w * along, -dw * along - w * w * left};
    b1 = normalized(cross(y_c, b3));
    b2 = cross(b3, b1);
  }
  Eigen::Matrix3d r, dr, ddr;
  r << b1.v, b2.v, b3.v;
  dr << b1.d1, b2.d1, b3.d1;
  ddr << b1.d2, b2.d2, b3.d2;
  FlatAttitude out;
  out.rotation = r;
  out.body_rates_rad_s = vee(r.transpose() * dr);
  // R'' = R (W^ W^ + W'^): W^ W^ is symmetric, so W' is the skew part of R^T R''.
  out.body_accel_rad_s2 = vee(r.transpose() * ddr);
  return out;
}

}  // namespace rotorlab
