// rotorlab analyze: step-response figures (rise, 63 % time constant, overshoot, 2 % settling, steady-state
// error) of every reference channel in a trajectory CSV, as a text table (default), CSV or JSON.
#include <cstdio>
#include <string>
#include <vector>

#include "app/command.h"
#include "plot/step_response.h"
#include "sim/input_error.h"
#include "sim/trajectory_table.h"

namespace rotorlab {
namespace {

int run_analyze(const std::vector<std::string>& args) {
  check_flags(args, {"--trajectory", "--json", "--csv"});
  const std::vector<std::string> extra = positionals(args, {"--trajectory"});
  if (!extra.empty()) throw InputError("unexpected argument '" + extra.front() + "'");
  const std::string csv = flag_value(args, "--trajectory", "");
  if (csv.empty()) throw InputError("analyze needs --trajectory CSV");
  if (has_flag(args, "--json") && has_flag(args, "--csv")) throw InputError("choose one of --json and --csv");

  const TrajectoryTable table = TrajectoryTable::read_csv(csv);
  const std::vector<StepMetrics> steps = analyze_steps(table);
  std::string out;
  if (has_flag(args, "--json")) {
    out = step_report_json(steps);
  } else if (has_flag(args, "--csv")) {
    out = step_report_csv(steps);
  } else {
    out = step_report_text(steps, step_channels(table));
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}

const bool kRegistered =
    register_command({"analyze", "analyze --trajectory CSV [--json|--csv]", &run_analyze});

}  // namespace
}  // namespace rotorlab
