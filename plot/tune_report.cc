#include "plot/tune_report.h"

#include "plot/step_figures.h"
#include "sim/tune/tune_report.h"

namespace rotorlab {

std::vector<std::string> write_tune_steps(const TuneResult& result, const std::string& dir) {
  return write_tune_experiments(result, dir,
                                [](const TrajectoryTable& table, const std::vector<StepMetrics>& steps,
                                   const std::string& folder) { return write_step_figures(table, steps, folder); });
}

}  // namespace rotorlab
