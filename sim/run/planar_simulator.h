#pragma once
// Runs a planar scene (scene.model == kPlanar, lab exercises A-D) from scene.planar (sim/planar/planar_setup.h).
// Columns: the multirotor contract (with the airframe's rotor speeds from its inverse mixer, for the
// renderer) plus x_p, z_p (down), theta, theta_ref, T, tau.
#include "sim/run/simulator.h"
#include "sim/spec/scene.h"

namespace rotorlab {

SimulationResult simulate_planar(const Scene& scene, const SimulateOptions& options);

}  // namespace rotorlab
