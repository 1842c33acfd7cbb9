#pragma once
// What `rotorlab tune` writes besides tuned.yaml, in numbers: the report (per loop: the model's first guess,
// the refined gains, rise, tau, overshoot and settling before and after, simulations) and each loop's
// before/after step experiment as a CSV. No figures here: plot/tune_report.h adds the step figures beside
// the CSVs, so a build without plot/ still writes every number.
#include <functional>
#include <string>
#include <vector>

#include "sim/tune/gain_tuner.h"
#include "trajectory/step_metrics.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

std::string tune_report_text(const std::string& scene_file, const TuneResult& result, const TuneOptions& options);
std::string tune_report_json(const std::string& scene_file, const TuneResult& result, const TuneOptions& options);

// Draws the figures of one experiment's `steps` into `dir` and returns the paths it wrote.
using TuneStepFigures = std::function<std::vector<std::string>(
    const TrajectoryTable& table, const std::vector<StepMetrics>& steps, const std::string& dir)>;

// DIR/before/ and DIR/after/ (each through an AtomicFolder): <loop>.csv, the experiment that
// `rotorlab analyze --trajectory DIR/after/<loop>.csv` measures again, and what `figures` (when set) draws of
// its step beside it. Returns the final paths written.
std::vector<std::string> write_tune_experiments(const TuneResult& result, const std::string& dir,
                                                const TuneStepFigures& figures = {});

}  // namespace rotorlab
