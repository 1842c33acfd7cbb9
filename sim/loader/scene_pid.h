#pragma once
// The one reader of PID gain sections (scene layer), for the cascade's 3-axis loops and the planar
// model's scalar loops:   KEY: {kp, ki, kd, integral_limit, derivative_filter_s}
// Three-axis sections give each gain as [x, y, z]; one-axis sections as a number (axis 0 of PidGains).
// Missing keys keep the fallback's values; every gain and limit must be >= 0.
#include <string>

#include "core/yaml/yaml_fields.h"
#include "sim/control/pid.h"

namespace rotorlab {

struct PidSectionShape {
  int axes = 3;                    // 3: [x, y, z] per gain; 1: a number per gain
  bool derivative = true;          // kd allowed (inner rate loops of the planar exercises have none)
  bool derivative_filter = true;   // derivative_filter_s allowed
};

PidGains read_pid_gains(const YamlSection& parent, const std::string& key, const PidGains& fallback,
                        const PidSectionShape& shape = {});

}  // namespace rotorlab
