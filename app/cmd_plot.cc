// rotorlab plot: the state figures of a trajectory CSV (scopes after a run), into DIR/plots/.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/interrupt_signals.h"
#include "app/output_folder.h"
#include "app/render_setup.h"
#include "app/scene_loading.h"
#include "plot/state_plots.h"
#include "sim/input_error.h"
#include "sim/trajectory_table.h"

namespace rotorlab {
namespace {

constexpr const char* kUsage = "plot --trajectory CSV -o DIR [--scene SCENE.yaml] [--format svg|pdf|none]";
const std::vector<std::string> kValued = {"--scene", "--trajectory", "-o", "--format"};
constexpr const char* kHelp =
    "The state figures of a trajectory CSV (position, attitude, velocity, rates, rotors, thrust, torques and an\n"
    "overview) as PNG plus a vector copy, into DIR/plots/; groups whose columns are missing are skipped.\n"
    "  --trajectory CSV       the trajectory table to plot (required)\n"
    "  -o DIR                 output folder; figures go to DIR/plots/ (required; created, exit 1 if it cannot be)\n"
    "  --scene SCENE.yaml     title (render.title, else the scene's file name) and rotor speed limits from the\n"
    "                         scene (default: title = the CSV's name)\n"
    "  --format svg|pdf|none  vector copy of each figure beside the PNG (default svg)\n";

int run_plot(const std::vector<std::string>& args) {
  const std::vector<std::string> extra = positionals(args, kValued);
  if (!extra.empty()) throw InputError("unexpected argument '" + extra.front() + "'");
  const std::string csv = flag_value(args, "--trajectory", "");
  const std::string out = flag_value(args, "-o", "");
  if (csv.empty() || out.empty()) throw InputError("plot needs --trajectory CSV and -o DIR");
  const std::string format = flag_value(args, "--format", "svg");
  if (format != "svg" && format != "pdf" && format != "none") {
    throw InputError("option --format '" + format + "': allowed are svg, pdf, none");
  }

  const std::string scene_path = flag_value(args, "--scene", "");
  PlotOptions options;
  if (!scene_path.empty()) {
    const Scene scene = load_checked_scene(scene_path, "plot");
    options = plot_options_for(scene, settings_from_scene(scene).title);
  }
  if (options.title.empty()) options.title = std::filesystem::path(csv).filename().string();
  options.vector_format = format == "none" ? "" : format;

  const TrajectoryTable table = TrajectoryTable::read_csv(csv);
  if (table.rows() == 0) {
    throw InputError(csv + ": the trajectory has a header but no data rows; plot needs at least one row of numbers");
  }
  const OutputFolderLock lock = prepare_output_folder(out);  // DIR/plots/ itself only once there is something to plot
  options.stop = &InterruptSignals::stop();
  const std::string dir = (std::filesystem::path(out) / "plots").string();
  const PlotReport report = write_state_plots(table, options, dir);
  for (const SkippedGroup& s : report.skipped) {
    std::printf("skipped %s: %s\n", s.group.c_str(), s.reason.c_str());
  }
  if (report.groups.empty()) throw InputError(csv + ": nothing to plot (every group lacks its columns)");
  std::printf("wrote %zu figures (%zu groups + overview) to %s\n", report.files.size(), report.groups.size(),
              dir.c_str());
  return 0;
}

const bool kRegistered = register_command({"plot", kUsage, kValued, {}, kHelp, &run_plot});

}  // namespace
}  // namespace rotorlab
