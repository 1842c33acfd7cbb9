// rotorlab analyze: step-response figures (rise, 63 % time constant, overshoot, 2 % settling, steady-state
// error) of every reference channel in a trajectory CSV, as a text table (default), CSV or JSON; with -o DIR
// also DIR/step_response.{txt,csv,json} and DIR/step_<channel>.png.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/output_folder.h"
#include "plot/step_response.h"
#include "sim/input_error.h"
#include "sim/trajectory_table.h"

namespace rotorlab {
namespace {

constexpr const char* kUsage = "analyze --trajectory CSV [--json|--csv] [-o DIR]";
const std::vector<std::string> kValued = {"--trajectory", "-o"};
const std::vector<std::string> kSwitches = {"--json", "--csv"};
constexpr const char* kHelp =
    "Step-response figures of every reference channel (x, y, z, yaw) of a trajectory CSV: rise time (s), 63 %\n"
    "time constant (s), overshoot (%), 2 % settling time (s), steady-state error (m, or rad for angles; the text\n"
    "table gives angles in degrees too: 0.5236 (30.00 deg)).\n"
    "  --trajectory CSV       the trajectory table to analyse (required)\n"
    "  --json                 print JSON instead of the text table (default: text)\n"
    "  --csv                  print CSV instead of the text table\n"
    "  -o DIR                 also write DIR/step_response.{txt,csv,json} and DIR/step_<channel>.png\n"
    "                         (default: print only; DIR is created first, exit 1 if it cannot be)\n";

int run_analyze(const std::vector<std::string>& args) {
  const std::vector<std::string> extra = positionals(args, kValued);
  if (!extra.empty()) throw InputError("unexpected argument '" + extra.front() + "'");
  const std::string csv = flag_value(args, "--trajectory", "");
  if (csv.empty()) throw InputError("analyze needs --trajectory CSV");
  if (has_flag(args, "--json") && has_flag(args, "--csv")) throw InputError("choose one of --json and --csv");

  // -o DIR: also the report files and one figure per channel, as `run` writes next to its plots. Checked
  // after the CSV (a bad file leaves no empty folder) and before the analysis.
  const std::string dir = flag_value(args, "-o", "");
  const TrajectoryTable table = TrajectoryTable::read_csv(csv);
  if (table.rows() == 0) {
    throw InputError(csv + ": the trajectory has a header but no data rows; analyze needs at least one row of numbers");
  }
  if (!table.has("t")) throw InputError(csv + ": no column 't' (time), needed for step responses");
  std::optional<OutputFolderLock> lock;
  if (!dir.empty()) lock.emplace(prepare_output_folder(dir));
  const std::vector<StepMetrics> steps = analyze_steps(table);
  if (!dir.empty()) write_step_report(table, steps, dir);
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

const bool kRegistered = register_command({"analyze", kUsage, kValued, kSwitches, kHelp, &run_analyze});

}  // namespace
}  // namespace rotorlab
