#pragma once
// Step-response figures: for each reference channel with steps, the state (solid) and reference (dashed)
// over the run, and for every step the 2 % settling band, the 63.2 % point (the time constant) and the
// settling point, labelled with their values, so students see where the numbers come from.
// Not thread-safe with other PLplot users (see plot/plplot_stream.h).
#include <string>
#include <vector>

#include "trajectory/step_metrics.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

// Writes dir/step_<channel>.png for each channel that has steps in `steps` (from analyze_steps(table)).
// Returns the paths written. Creates dir. Angles are drawn in degrees.
std::vector<std::string> write_step_figures(const TrajectoryTable& table, const std::vector<StepMetrics>& steps,
                                            const std::string& dir, int width_px = 1600, int height_px = 900);

// Writes the report of `steps` (from analyze_steps(table)): dir/step_response.txt, .csv and .json (each via
// a temporary file and rename) and one figure dir/step_<channel>.png per channel with steps
// (write_step_figures); creates dir. Returns the paths written, in that order. Throws
// std::runtime_error if a file cannot be written.
std::vector<std::string> write_step_report(const TrajectoryTable& table, const std::vector<StepMetrics>& steps,
                                           const std::string& dir);

}  // namespace rotorlab
