#pragma once
// The force elements a scene turns on, as a list of specs (Scene::force_elements): each holds its
// element's own typed config and makes the element for a run. The kinds, in the order their forces are
// summed, are registered in force_element_kinds.cc; their scene sections are read by the readers in
// sim/loader/force_element_readers.cc.
//
// Adding a force element:
//   1. sim/forces/my_element.{h,cc}: a class deriving from ForceElement (force_element.h), and
//      sim/forces/my_element_config.h: its plain config struct.
//   2. One overload ForceElementSpec force_element_spec(const MyElementConfig&): declared below (with the
//      #include of its config header), defined in force_element_kinds.cc: its kind name, its place in
//      the sum and its maker.
//   3. Its reader and ONE line in sim/loader/force_element_readers.cc's list; that line also makes its
//      section a key the scene loader accepts.
#include <any>
#include <memory>
#include <string>

#include "sim/forces/aerodynamics_config.h"
#include "sim/forces/contact_config.h"
#include "sim/forces/force_element.h"
#include "sim/forces/ground_effect_config.h"

namespace rotorlab {

struct Scene;

struct ForceElementSpec {
  std::string kind;  // "ground_effect", "contact", "aerodynamics": the scene section's name
  int order = 0;     // place in the sum of forces (after the rotors' and the arm joints')
  std::any config;   // the element's config struct (GroundEffectConfig, ContactConfig, ...)
  // The element for a run of `scene`, from `config`.
  std::shared_ptr<ForceElement> (*make)(const Scene& scene, const std::any& config) = nullptr;
};

ForceElementSpec force_element_spec(const GroundEffectConfig& config);
ForceElementSpec force_element_spec(const ContactConfig& config);
ForceElementSpec force_element_spec(const AerodynamicsConfig& config);  // in the scene's wind

}  // namespace rotorlab
