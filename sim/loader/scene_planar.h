#pragma once
// Scene layer: the planar section (sim/planar/planar_setup.h lists its keys) into a PlanarSetup, once at load.
#include "sim/planar/planar_setup.h"

namespace rotorlab {

class YamlSection;
struct Airframe;

// Defaults from the airframe (mass, I_yy, gravity). InputError with file:line for bad keys and values.
PlanarSetup read_planar(const YamlSection& planar, const Airframe& airframe);

}  // namespace rotorlab
