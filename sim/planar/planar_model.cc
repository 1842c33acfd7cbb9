#include "sim/planar/planar_model.h"

#include <cmath>

namespace rotorlab {

PlanarState PlanarModel::derivative(const PlanarState& s, const PlanarInput& u) const {
  PlanarState d;
  const double theta = s[2];
  d[0] = s[3];
  d[1] = s[4];
  d[2] = s[5];
  d[3] = std::sin(theta) * u.thrust_N / p_.mass_kg;
  d[4] = p_.gravity_m_s2 - std::cos(theta) * u.thrust_N / p_.mass_kg;
  d[5] = u.torque_N_m / p_.inertia_yy_kg_m2;
  return d;
}

}  // namespace rotorlab
