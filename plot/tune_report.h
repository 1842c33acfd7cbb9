#pragma once
// What `rotorlab tune` writes besides tuned.yaml: the report (per loop: the model's first guess, the refined
// gains, rise, tau, overshoot and settling before and after, simulations), the comment on each gain, the
// edits that make tuned.yaml, and the before/after step figures and CSVs of each loop's experiment.
#include <string>
#include <vector>

#include "sim/tune/gain_tuner.h"
#include "sim/loader/scene_tuned_gains.h"

namespace rotorlab {

std::string tune_report_text(const std::string& scene_file, const TuneResult& result, const TuneOptions& options);
std::string tune_report_json(const std::string& scene_file, const TuneResult& result, const TuneOptions& options);

// One edit per gain key that a loop set (two loops on one key, as rate.kp for rate and yaw_rate, share it):
// the new value and "attitude tau 0.200 s (target 0.2 s), overshoot 0.12 %" for each loop behind it.
std::vector<GainText> tuned_gain_texts(const TuneResult& result, bool planar);

// DIR/before/ and DIR/after/ (each through an AtomicFolder): step_<channel>.png (plot/step_figures.h) and
// <loop>.csv with its <loop>.schema.json, the experiment that `rotorlab analyze --trajectory
// DIR/after/<loop>.csv` measures again.
std::vector<std::string> write_tune_steps(const TuneResult& result, const std::string& dir);

}  // namespace rotorlab
