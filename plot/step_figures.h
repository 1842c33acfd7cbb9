#pragma once
// Step-response figures: for each reference channel with steps, the state (solid) and reference (dashed)
// over the run, and for every step the 2 % settling band, the 63.2 % point (the time constant) and the
// settling point, labelled with their values, so students see where the numbers come from.
// Not thread-safe with other PLplot users (see plot/plplot_stream.h).
#include <string>
#include <vector>

#include "plot/step_response.h"
#include "sim/trajectory_table.h"

namespace rotorlab {

// Writes dir/step_<channel>.png for each channel that has steps in `steps` (from analyze_steps(table)).
// Returns the paths written. Creates dir. Angles are drawn in degrees.
std::vector<std::string> write_step_figures(const TrajectoryTable& table, const std::vector<StepMetrics>& steps,
                                            const std::string& dir, int width_px = 1600, int height_px = 900);

}  // namespace rotorlab
