#pragma once
// Scene layer: the planar section (sim/planar/planar_setup.h lists its keys) into a PlanarSetup, once at load.
#include <string>

#include "sim/planar/planar_setup.h"

namespace rotorlab {

class YamlSection;
struct Airframe;

// Defaults from the airframe (mass, I_yy, gravity). InputError with file:line for bad keys and values.
PlanarSetup read_planar(const YamlSection& planar, const Airframe& airframe);

// What a planar scene flies, as its controller type: "planar_" and the mode ("planar_pitch", "planar_full";
// "planar_open_loop" holds the scene's inputs with no feedback).
std::string planar_controller_type(PlanarMode mode);

}  // namespace rotorlab
