#pragma once
// Step-response figures of a run: for each step in a reference channel (every "<s>_ref" column that has
// a matching state column "<s>": x, y, z, yaw, the planar pitch/x/z, ...), measured over its own window:
// from the step up to the next change of any channel's reference (or the end of the run), so a later step
// on another axis, which disturbs this one, is not counted as this step's overshoot (a reference equal to its
// state at every sample, an axis nothing commands, ends no window):
//   rise time      10 % -> 90 % of the step (first crossings, linear interpolation between samples)
//   time constant  time to 63.2 % (1 - 1/e): the first-order time constant the lab exercises ask for
//   overshoot      peak beyond the new reference, in % of the step (0 if it never passes it)
//   settling time  after the step, the last time the error leaves the 2 % band (empty if it ends outside)
//   ss error       reference minus state at the end of the window
// A step is a jump of at least min_step_size between two samples after which the reference holds
// (so a linear or minimum-jerk reference is not taken for a train of steps). A reference that differs
// from the state at the first sample counts as a step at t = start. Channels of kind angle in the table's
// schema (roll, pitch, yaw, and whatever else the writer declared an angle) compare wrapped differences, so
// a yaw step across +-180 deg is measured the short way; the unit is the schema's too.
#include <optional>
#include <string>
#include <vector>

#include "core/stop_request.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct StepOptions {
  double min_step_size = 1e-3;  // [m or rad] smaller jumps are not steps
  double settle_band = 0.02;    // fraction of the step
  const StopRequest* stop = nullptr;  // polled between channels (Ctrl-C)
};

struct StepMetrics {
  std::string run;              // the run's label when several runs are compared ("" for one run)
  std::string channel;          // "x", "yaw", "theta"
  std::string unit;             // the state column's unit in the table's schema ("m", "rad", "rad/s", "" if none)
  double t_step_s = 0.0;        // first sample with the new reference
  double t_end_s = 0.0;         // last sample of the window
  double start_value = 0.0;     // state at the step
  double reference = 0.0;       // new reference
  std::optional<double> rise_time_s;
  std::optional<double> time_constant_s;  // time to 63.2 %
  double overshoot_percent = 0.0;
  std::optional<double> settling_time_s;  // empty: still outside the band at the end of the window
  double steady_state_error = 0.0;        // reference - state at t_end_s
};

// The schema group of a "<s>_ref" column that a controller computes (an outer loop's output) rather than the
// scene commands: such a channel is not reported, and its changes end no other step's window.
constexpr const char* kComputedReferenceGroup = "control";

// The reference channels a table has (prefixes s with both s_ref and s columns, the s_ref not of group
// kComputedReferenceGroup), in column order.
std::vector<std::string> step_channels(const TrajectoryTable& table);

// Every step of every channel, in channel order then time order. Needs column t (InputError otherwise).
std::vector<StepMetrics> analyze_steps(const TrajectoryTable& table, const StepOptions& options = {});

// The numbers of a step under the names of step_response.csv's columns and .json's keys, in their order
// (t_step_s, t_end_s, from, to, rise_time_s, time_constant_s, overshoot_percent, settling_time_s,
// steady_state_error): the one list that the CSV, the JSON and the Python bindings write. Empty: never reached.
struct StepFigure {
  const char* name;
  std::optional<double> value;
};
std::vector<StepFigure> step_figures(const StepMetrics& step);

// Plain text table, CSV (header + one row per step, empty cells for missing values) and JSON array. When
// any step has a run label, each gains a first column / key "run".
std::string step_report_text(const std::vector<StepMetrics>& steps, const std::vector<std::string>& channels);
std::string step_report_csv(const std::vector<StepMetrics>& steps);
std::string step_report_json(const std::vector<StepMetrics>& steps);

// Several runs in one report: each run's steps labelled with its name, ordered by channel (the table's column
// order of the first run that has it), then step time, then run, so the same step of every run is adjacent.
std::vector<StepMetrics> compare_runs(const std::vector<std::string>& labels,
                                      const std::vector<std::vector<StepMetrics>>& steps_per_run);

// dir/step_response.txt, .csv and .json of `steps` (no figures: for reports of several runs). Returns the paths.
std::vector<std::string> write_step_tables(const std::vector<StepMetrics>& steps,
                                           const std::vector<std::string>& channels, const std::string& dir);

}  // namespace rotorlab
