// rotorlab plot: the state figures of a trajectory CSV (scopes after a run), into DIR/plots/.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/interrupt_signals.h"
#include "app/multi_run.h"
#include "app/output_folder.h"
#include "app/render_setup.h"
#include "app/scene_loading.h"
#include "core/input_error.h"
#include "plot/ground_effect_figure.h"
#include "plot/run_comparison.h"
#include "plot/state_plots.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace {

constexpr const char* kUsage =
    "plot --trajectory CSV [--trajectory CSV ... [--label L ...]] -o DIR [--scene SCENE.yaml] [--format svg|pdf|none]";
const std::vector<std::string> kValued = {"--scene", "--trajectory", "-o", "--format", "--label"};
constexpr const char* kHelp =
    "The state figures of a trajectory CSV (position, attitude, velocity, rates, rotors, thrust, torques and an\n"
    "overview) as PNG plus a vector copy, into DIR/plots/; groups whose columns are missing are skipped.\n"
    "  --trajectory CSV       the trajectory table to plot (required); 2 to 4 times: the runs on the same axes,\n"
    "                         one colour per run, as DIR/plots/compare_<group>.png (one cell per signal)\n"
    "  --label TEXT           several runs: one name per --trajectory (default: the CSV's folder name or stem)\n"
    "  -o DIR                 output folder; figures go to DIR/plots/ (required; created, exit 1 if it cannot be)\n"
    "  --scene SCENE.yaml     title (render.title, else the scene's file name) and rotor speed limits from the\n"
    "                         scene (default: title = the CSV's name); a scene with ground_effect also gets\n"
    "                         ground_effect_model.png: T/T_inf against z/R, both formulas, the scene's model\n"
    "                         and points measured from the run (plot/ground_effect_figure.h)\n"
    "  --format svg|pdf|none  vector copy of each figure beside the PNG (default svg)\n";

// Several runs on the same axes (plot/run_comparison.h).
int plot_several(const std::vector<std::string>& args, const std::vector<std::string>& csvs, PlotOptions options,
                 const std::string& out) {
  if (csvs.size() > kMaxRuns) {
    throw InputError("--trajectory given " + std::to_string(csvs.size()) + " times: at most " +
                     std::to_string(kMaxRuns) + " runs on one set of axes");
  }
  std::vector<std::string> labels = flag_values(args, "--label");
  if (!labels.empty() && labels.size() != csvs.size()) {
    throw InputError("--label given " + std::to_string(labels.size()) + " times for " + std::to_string(csvs.size()) +
                     " trajectories: give one per --trajectory, in the same order");
  }
  std::vector<TrajectoryTable> tables;
  for (size_t i = 0; i < csvs.size(); ++i) {
    tables.push_back(TrajectoryTable::read_csv(csvs[i]));
    if (!tables.back().has("t")) throw InputError(csvs[i] + ": no column 't' (time); plot needs it");
    if (tables.back().rows() == 0) throw InputError(csvs[i] + ": the trajectory has a header but no data rows");
    if (labels.size() < csvs.size()) labels.push_back(run_label_from_csv(csvs[i]));
  }
  std::vector<ComparedRun> runs;
  for (size_t i = 0; i < csvs.size(); ++i) runs.push_back({labels[i], &tables[i]});
  if (options.title.empty()) {
    for (const std::string& l : labels) options.title += (options.title.empty() ? "" : " vs ") + l;
  }
  const OutputFolderLock lock = prepare_output_folder(out, {"plots"});
  options.stop = &InterruptSignals::stop();
  const std::string dir = (std::filesystem::path(out) / "plots").string();
  const PlotReport report = write_comparison_plots(runs, options, dir);
  for (const SkippedGroup& s : report.skipped) std::printf("skipped %s: %s\n", s.group.c_str(), s.reason.c_str());
  std::printf("wrote %zu files (%zu groups, %zu runs on each) to %s\n", report.files.size(), report.groups.size(),
              runs.size(), dir.c_str());
  return 0;
}

int run_plot(const std::vector<std::string>& args) {
  const std::vector<std::string> extra = positionals(args, kValued);
  if (!extra.empty()) throw InputError("unexpected argument '" + extra.front() + "'");
  const std::vector<std::string> csvs = flag_values(args, "--trajectory");
  const std::string csv = csvs.empty() ? "" : csvs[0];
  const std::string out = flag_value(args, "-o", "");
  if (csv.empty() || out.empty()) throw InputError("plot needs --trajectory CSV and -o DIR");
  if (csvs.size() == 1 && has_flag(args, "--label")) {
    throw InputError("--label names runs when --trajectory is given more than once");
  }
  const std::string format = flag_value(args, "--format", "svg");
  if (format != "svg" && format != "pdf" && format != "none") {
    throw InputError("option --format '" + format + "': allowed are svg, pdf, none");
  }

  const std::string scene_path = flag_value(args, "--scene", "");
  PlotOptions options;
  std::optional<Scene> scene;
  if (!scene_path.empty()) {
    scene = load_checked_scene(scene_path, "plot");
    options = plot_options_for(*scene, settings_from_scene(*scene).title);
  }
  options.vector_format = format == "none" ? "" : format;
  if (csvs.size() > 1) return plot_several(args, csvs, options, out);
  if (options.title.empty()) options.title = std::filesystem::path(csv).filename().string();

  const TrajectoryTable table = TrajectoryTable::read_csv(csv);
  if (table.rows() == 0) {
    throw InputError(csv + ": the trajectory has a header but no data rows; plot needs at least one row of numbers");
  }
  const OutputFolderLock lock = prepare_output_folder(out, {"plots"});  // DIR/plots/ only once there is something to plot
  options.stop = &InterruptSignals::stop();
  const std::string dir = (std::filesystem::path(out) / "plots").string();
  PlotReport report = write_state_plots(table, options, dir);
  if (scene) {
    for (std::string& f : write_ground_effect_figure(*scene, table, options, dir)) report.files.push_back(std::move(f));
  }
  for (const SkippedGroup& s : report.skipped) {
    std::printf("skipped %s: %s\n", s.group.c_str(), s.reason.c_str());
  }
  if (report.groups.empty()) throw InputError(csv + ": nothing to plot (every group lacks its columns)");
  std::printf("wrote %zu figures (%zu groups + overview) to %s\n", report.files.size(), report.groups.size(),
              dir.c_str());
  return 0;
}

const bool kRegistered = register_command({"plot", kUsage, kValued, {}, kHelp, &run_plot, {"--trajectory", "--label"}});

}  // namespace
}  // namespace rotorlab
