#pragma once
// The scene layer's readers for the `aerodynamics:` and `wind:` sections (aerodynamics.h, wind.h).
#include "core/yaml/yaml_fields.h"
#include "sim/forces/aerodynamics_config.h"
#include "sim/forces/wind.h"

namespace rotorlab {

// `aerodynamics: {c_Dx, c_Dy, c_Dz, k_d, k_z, k_h, k_flap}`: absent -> off; present -> on, each
// coefficient >= 0 and defaulting to RotorPy's Hummingbird value.
AerodynamicsConfig read_aerodynamics(const YamlSection& root);
// `wind: {constant_m_s, gust: {...}, dryden: {...}}`: absent -> still air. Wind acts only through the
// aerodynamics terms, so a wind without an `aerodynamics:` section is refused.
WindConfig read_wind(const YamlSection& root, const AerodynamicsConfig& aerodynamics);

}  // namespace rotorlab
