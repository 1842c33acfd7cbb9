#pragma once
// The `ground_effect:` section's reader. Messages name FILE:LINE and field.
#include "core/yaml/yaml_fields.h"
#include "sim/forces/ground_effect.h"
#include "sim/model/airframe.h"

namespace rotorlab {

// `ground_effect: {model, min_height_over_radius, body_lift_coefficient, compensate}`; absent: none.
GroundEffectConfig read_ground_effect(const YamlSection& root, const Airframe& airframe);

}  // namespace rotorlab
