#pragma once
// The figures of `rotorlab tune`'s report: sim/tune/tune_report.h's before/after experiments with the step
// figures (plot/step_figures.h) beside each CSV.
#include <string>
#include <vector>

#include "sim/tune/gain_tuner.h"

namespace rotorlab {

// DIR/before/ and DIR/after/ (each through an AtomicFolder): step_<channel>.png and <loop>.csv with its
// <loop>.schema.json, the
// experiment that `rotorlab analyze --trajectory DIR/after/<loop>.csv` measures again.
std::vector<std::string> write_tune_steps(const TuneResult& result, const std::string& dir);

}  // namespace rotorlab
