#include "app/simulation_overrides.h"

#include <limits>

#include "app/command.h"
#include "core/input_error.h"
#include "sim/run/simulator.h"

namespace rotorlab {

void apply_simulation_overrides(const std::vector<std::string>& args, Scene& scene) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (const auto rate = number_flag(args, "--log-rate", 0.0, kMax, "a number > 0", true)) {
    scene.simulation.log_period_s = 1.0 / *rate;
  }
  if (const auto duration = number_flag(args, "--duration", 0.0, kMax, "a number > 0", true)) {
    if (*duration < scene.simulation.dynamics_step_s) {
      throw InputError("option --duration " + flag_value(args, "--duration", "") +
                       ": allowed: at least the scene's dynamics step (" +
                       std::to_string(scene.simulation.dynamics_step_s) + " s)");
    }
    scene.simulation.duration_s = *duration;
  }
  if (has_flag(args, "--log-rate") || has_flag(args, "--duration")) {
    scene.simulation.log_rows_where = scene.file + ": options --duration/--log-rate";
    step_grid(scene.simulation, scene.simulation.log_rows_where);  // the work they ask for, checked first
  }
}

}  // namespace rotorlab
