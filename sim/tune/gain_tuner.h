#pragma once
// `rotorlab tune`: gains that give each targeted loop its 63 % time constant (within the search's 2 %) with
// overshoot at most max_overshoot_percent, inner loops first. Per target (sim/tune/tune_loops.h):
//   1. the loop inside it ("enclosed": the next loop in, or the motors) is measured by its own step
//      experiment; the target must be min_ratio times slower than it, else it is refused with the numbers;
//   2. the first guess from the loop model (sim/tune/tune_loop_model.h): a pair (this loop and its inner one,
//      when that is no target itself) placed at poles -p, -pair_ratio p, or one loop, with the enclosed
//      loop (or the actuators) as a first-order lag in the model;
//   3. the simulator in the loop: a 1-D search (sim/tune/tune_search.h) on a scale of the guessed gains, each
//      candidate flown in the loop's step experiment (sim/tune/tune_experiment.h) and measured by
//      trajectory/step_metrics.h, the numbers `rotorlab analyze` prints. A pair that overshoots is placed again
//      with 1.5 x the pole ratio (up to 3 times).
// Every gain is rounded to 4 significant digits before it flies, so tuned.yaml reproduces the numbers.
// Refusals throw InputError with the numbers: a target faster than the enclosed loop allows, a z or vz
// target the rotors' thrust cannot reach, a target the search cannot reach (the limit that saturates),
// an overshoot it cannot bring under the limit.
#include <string>
#include <vector>

#include "core/stop_request.h"
#include "sim/spec/scene.h"
#include "sim/tune/tune_loops.h"
#include "trajectory/step_metrics.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct TuneTarget {
  std::string loop;
  double tau_s = 0.0;
  std::string option;  // as given, for messages: "--target attitude=0.2"
};

struct TuneOptions {
  double max_overshoot_percent = 5.0;
  double min_ratio = 3.0;    // an enclosed loop at least this much faster (t63) than the loop around it
  double pair_ratio = 4.0;   // first placement of a pair's poles: fast = pair_ratio x slow
  double tolerance = 0.02;   // the search stops within this fraction of the target
  const StopRequest* stop = nullptr;
};

struct LoopTune {
  std::string loop;
  double target_s = 0.0;
  std::vector<std::string> tuned;          // the loops whose kp it set (the loop, and its inner one in a pair)
  std::vector<double> guess_kp, refined_kp;  // per loop of `tuned`
  std::string model;                       // the first guess in words (poles, lag)
  std::string enclosed;                    // the loop inside it (or "motors" / "controller hold")
  double enclosed_tau_s = 0.0;
  double pair_ratio = 0.0;                 // 0: not a pair
  int simulations = 0;                     // step experiments flown by the search
  std::optional<StepMetrics> before;       // with the scene's gains (none: no step measured)
  StepMetrics after;
  TrajectoryTable before_table, after_table;
};

struct TuneResult {
  TunableGains before, after;
  std::vector<LoopTune> loops;  // in tuning order (inner loops first)
};

TuneResult tune_gains(const Scene& scene, const TunableGains& gains, const std::vector<TuneTarget>& targets,
                      const TuneOptions& options = {});

// Measures one loop's step experiment with `gains`: the metrics of its first step (none if the run has no
// step in its channel, or diverged) and the table.
struct LoopMeasurement {
  std::optional<StepMetrics> metrics;
  bool diverged = false;
  TrajectoryTable table;
};
LoopMeasurement measure_loop(const Scene& scene, const TunableGains& gains, const LoopSpec& loop, double tau_target_s,
                             const StopRequest* stop = nullptr);

}  // namespace rotorlab
