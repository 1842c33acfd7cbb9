// rotorlab render --trajectory CSV -o DIR [--scene SCENE.yaml] [--ned] [--frames] [--still T] [--panels SPEC] [--quiet] [render options]
// rotorlab run SCENE.yaml -o DIR [--duration S] [--format csv|mat] [--frames] [--still T] [--panels SPEC] [--no-plots] [--export] [--quiet] [render options]
// `render` draws a trajectory CSV (from `simulate` or any other source) to DIR/video.mp4; `run` simulates
// the scene to DIR/trajectory.csv (and with --format mat DIR/trajectory.mat) first. The scene gives the airframe and its `render:` section; the command
// line overrides it (render/settings/render_overrides.h). Exit codes (app/command.h): 0 done, 2 bad input, 1 render
// failure or an output folder that cannot be written (checked before any work), 3 (run) the simulation
// diverged (the rows up to then are rendered; before a second row: nothing is plotted or rendered) or a flight
// check warned under --strict, 130 interrupted.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/command.h"
#include "app/flight_report.h"
#include "app/interrupt_signals.h"
#include "app/multi_run.h"
#include "app/output_folder.h"
#include "app/render_setup.h"
#include "app/replay_export.h"
#include "app/scene_loading.h"
#include "app/simulation_overrides.h"
#include "app/trajectory_import.h"
#include "app/trajectory_output.h"
#include "core/input_error.h"
#include "plot/scope_panels.h"
#include "plot/state_plots.h"
#include "render/overlay/hud_overlay.h"
#include "render/pipeline/render_pipeline.h"
#include "render/settings/render_overrides.h"
#include "render/settings/render_settings.h"
#include "sim/run/simulator.h"
#include "sim/spec/scene.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// The flags both commands take besides their own.
std::vector<std::string> with_render_flags(std::vector<std::string> valued) {
  for (const auto& f : render_override_valued_flags()) valued.push_back(f);
  return valued;
}

std::vector<std::string> with_render_switches(std::vector<std::string> switches) {
  for (const auto& f : render_override_switches()) switches.push_back(f);
  return switches;
}

const std::vector<std::string> kRenderValued =
    with_render_flags({"-o", "--scene", "--trajectory", "--still", "--panels", "--label", "--layout"});
const std::vector<std::string> kRenderSwitches = with_render_switches({"--frames", "--quiet", "--ned"});
const std::vector<std::string> kRunValued =
    with_render_flags({"-o", "--duration", "--log-rate", "--format", "--still", "--panels"});
const std::vector<std::string> kRunSwitches = with_render_switches({"--frames", "--quiet", "--no-plots", "--strict", "--export"});

// Plots and a video need a span of time: a run that diverged before its second row has neither.
constexpr size_t kMinRowsToDraw = 2;

// The largest |--still T|: the still is named still_T.TTTs.png, which stays a short name up to here (a
// trajectory's times since the Unix epoch still fit).
constexpr double kMaxStillTime_s = 1e10;

std::optional<double> still_time(const std::vector<std::string>& args) {
  return number_flag(args, "--still", -kMaxStillTime_s, kMaxStillTime_s,
                     "a trajectory time in seconds, -1e10 .. 1e10");
}

// Before anything is simulated or rendered: a bad combination costs the user nothing.
void check_combinations(const std::vector<std::string>& args) {
  if (has_flag(args, "--still") && has_flag(args, "--frames")) {
    throw InputError("--still writes one PNG only; it cannot be combined with --frames");
  }
  still_time(args);
}

// Without a scene: the airframe by rotor columns (app/render_setup.h), saying so.
Airframe default_airframe(const TrajectorySampler& trajectory, bool quiet) {
  const Airframe a = airframe_by_rotor_columns(trajectory);
  const std::string preset = a.name;
  if (!quiet) {
    std::fprintf(stderr, "rotorlab render: no --scene given: drawing a %s airframe (arm 0.17 m) with default render "
                 "settings; pass --scene SCENE.yaml for the scene's airframe and render section\n", preset.c_str());
  }
  return a;
}

void print_summary(const RenderJob& job, const RenderResult& r) {
  for (const auto& out : r.outputs) std::printf("wrote %s\n", out.c_str());
  if (job.still_s) return;
  const double video_s = static_cast<double>(r.frames) / job.settings.fps;
  std::printf("%lld frames (%.2f s at %g fps, %dx%d) in %.2f s: %.1f frames/s [%s]\n",
              static_cast<long long>(r.frames), video_s, job.settings.fps, job.settings.width_px,
              job.settings.height_px, r.wall_s, r.wall_s > 0 ? static_cast<double>(r.frames) / r.wall_s : 0.0,
              r.backend.c_str());
}

// Shared by both commands, once job.settings holds the command-line overrides: outputs, panels, HUD, then
// the pipeline.
int render_with(RenderJob job, const std::vector<std::string>& args, const std::string& title, const Scene* scene) {
  job.frames = has_flag(args, "--frames");
  job.still_s = still_time(args);
  job.quiet = has_flag(args, "--quiet");
  // Panels first (the first overlay decides where the 3D view goes), the HUD last, inside the view.
  const std::unique_ptr<FrameOverlay> panels = panels_for(scene, *job.trajectory, args, job.settings);
  if (panels) job.overlays.push_back(panels.get());
  const std::unique_ptr<FrameOverlay> hud =
      make_hud_overlay(job.settings, *job.trajectory, title, panels.get(), {}, hud_warnings(scene, job.trajectory->table()));
  job.overlays.push_back(hud.get());
  job.stop = &InterruptSignals::stop();  // installed for every command (app/command.cc): exits 130
  print_summary(job, render_trajectory(job));
  return 0;
}

// DIR/plots/ (state figures) and the step-response report, as `rotorlab plot` and `analyze` write them.
void write_plots(const Scene& scene, const std::string& title, const TrajectoryTable& table,
                 const std::string& out_dir) {
  const PlotReport report = write_run_plots(scene, title, table, out_dir, &InterruptSignals::stop());
  std::printf("wrote %zu plot files in %s\n", report.files.size(), (fs::path(out_dir) / "plots").c_str());
  for (const auto& s : report.skipped) std::printf("skipped %s: %s\n", s.group.c_str(), s.reason.c_str());
}

std::string required_out_dir(const std::vector<std::string>& args, const std::string& what) {
  const std::string dir = flag_value(args, "-o", "");
  if (dir.empty()) throw InputError("option -o DIR is required (the folder for " + what + ")");
  return dir;
}

constexpr const char* kRenderUsage =
    "render --trajectory CSV [--trajectory CSV ... --layout overlay|split --label L ...] -o DIR [--scene SCENE.yaml] [--ned] [--frames] [--still T] [--panels SPEC] [--quiet] "
    "[--width W --height H --fps F --speed X --slow A:B@X --start S --end S --crf N --preset P --gl osmesa|egl ...]";
constexpr const char* kRunUsage =
    "run SCENE.yaml -o DIR [--duration S] [--log-rate HZ] [--format csv|mat] [--frames] [--still T] [--panels SPEC] [--no-plots] [--strict] [--export] "
    "[--quiet] "
    "[render options as for render]";

// The options both commands share, then the render overrides (render/settings/render_overrides.h).
std::string shared_help() {
  return "  --frames               also write every frame as a PNG (default: video only)\n"
         "  --still T              write one PNG of trajectory time T, seconds, instead of the video\n"
         "  --quiet                no progress bar (default: shown only when stderr is a terminal)\n"
         "  --panels SPEC          scope panels beside the view: none | right|bottom[:GROUP,...][@FRACTION]\n"
         "                         (default: the scene's panels: section, else none)\n" +
         render_overrides_help();
}

std::string render_help() {
  return "Draws a trajectory CSV to DIR/video.mp4 (H.264); with --frames also DIR/frames/NNNNN.png, with --still T\n"
         "only DIR/still_T.TTTs.png. Exit codes: 0 done, 2 bad input, 1 render failure, 130 interrupted.\n"
         "  --trajectory CSV       the trajectory table (required; docs/reference/trajectory-csv.md lists the columns);\n"
         "                         give it 2 to 4 times for one video of several runs (same clock)\n"
         "  --layout L             several runs: overlay (one view, a colour and legend per run; default) | split\n"
         "                         (one pane per run, own camera, same time)\n"
         "  --label TEXT           several runs: one per --trajectory (default: scene title or file, else the\n"
         "                         CSV's folder name); --scene may be given once for all or once per run\n"
         "  -o DIR                 output folder (required)\n"
         "  --scene SCENE.yaml     airframe and render: section (default: a quad_x/hexa_x/octo_x by rotor columns)\n"
         "  --ned                  the CSV is NED (x north, y east, z down; body FRD), as PX4 and MATLAB's UAV\n"
         "                         Toolbox write it: converted to rotorlab's z-up world (default: z-up, ENU)\n" +
         shared_help();
}

std::string run_help() {
  return "Simulates SCENE.yaml to DIR/trajectory.csv, writes DIR/plots/ and the step report, then renders\n"
         "DIR/video.mp4 as render does. Exit codes: 0 done, 2 bad input, 1 render failure or an output folder\n"
         "that cannot be written, 3 the simulation diverged (the rows up to then are rendered) or a flight check\n"
         "warned under --strict, 130 interrupted. Flight checks as for simulate (docs/reference/limits-and-exit-codes.md \"Flight checks\").\n"
         "  -o DIR                 output folder (required; created)\n"
         "  --duration S           simulated time, seconds (default: the scene's simulation.duration_s)\n"
         "  --log-rate HZ          trajectory rows per second, Hz (default: 1 / simulation.log_period_s)\n" +
         std::string(kTrajectoryFormatHelp) +
         "  --no-plots             skip DIR/plots/ and the step-response report (default: written)\n"
         "  --strict               exit 3 when a flight check warns (default: warn, exit 0)\n"
         "  --export               also write the 3D replay, DIR/flight.glb and DIR/replay.html, of the video's span\n"
         "                         (docs/replays.md; default: none)\n" +
         shared_help();
}

// Several --trajectory: one video of all the runs (app/multi_run.h).
int render_several(const std::vector<std::string>& args) {
  const std::string layout = flag_value(args, "--layout", "overlay");
  if (layout != "overlay" && layout != "split") {
    throw InputError("option --layout '" + layout + "': allowed: overlay (all vehicles in one view) | split (one pane "
                     "per run, 2 to " + std::to_string(kMaxRuns) + ")");
  }
  RenderJob job;
  job.out_dir = required_out_dir(args, "video.mp4");
  const std::vector<RunInput> runs = load_runs(args);
  job.settings = runs[0].settings;
  job.trajectory = runs[0].trajectory.get();
  job.airframe = runs[0].airframe;
  const std::unique_ptr<FrameOverlay> panels = compared_panels(runs, args);
  MultiRunJob multi = multi_run_job(runs, layout, job.settings.width_px, job.settings.height_px, panels.get());
  job.views = std::move(multi.views);
  job.layout = multi.layout;
  if (panels) job.overlays.push_back(panels.get());  // first: it places the 3D area
  for (const auto& o : multi.overlays) job.overlays.push_back(o.get());
  job.frames = has_flag(args, "--frames");
  job.still_s = still_time(args);
  job.quiet = has_flag(args, "--quiet");
  const OutputFolderLock lock = prepare_output_folder(job.out_dir);
  try {
    print_summary(job, render_trajectory(job));
  } catch (const RenderInterrupted& e) {
    std::fprintf(stderr, "rotorlab: %s\n", e.what());
    return kExitInterrupted;
  }
  return 0;
}

int run_render(const std::vector<std::string>& args) {
  check_combinations(args);
  if (flag_values(args, "--trajectory").size() > 1) return render_several(args);
  if (has_flag(args, "--label") || has_flag(args, "--layout")) {
    throw InputError("--label and --layout are for several runs in one video (give --trajectory more than once)");
  }
  const auto extra = positionals(args, kRenderValued);
  if (!extra.empty()) throw InputError("unexpected argument '" + extra[0] + "'; the CSV goes after --trajectory");
  const std::string csv = flag_value(args, "--trajectory", "");
  if (csv.empty()) throw InputError("option --trajectory CSV is required (a trajectory table, e.g. from simulate)");
  RenderJob job;
  job.out_dir = required_out_dir(args, "video.mp4");
  const TrajectorySampler trajectory(import_for_drawing(csv, has_flag(args, "--ned")), csv);
  const std::string scene_file = flag_value(args, "--scene", "");
  std::optional<Scene> scene;
  if (!scene_file.empty()) {
    scene = load_checked_scene(scene_file, "render", &trajectory.table().columns());
    job.settings = settings_from_scene(*scene);
  }
  apply_render_overrides(job.settings, args);
  check_panels_fit(scene ? &*scene : nullptr, job.settings, args);
  job.trajectory = &trajectory;
  job.airframe = scene ? scene->airframe : default_airframe(trajectory, has_flag(args, "--quiet"));
  const OutputFolderLock lock = prepare_output_folder(job.out_dir);
  return render_with(job, args, hud_title(job.settings, scene_file, csv), scene ? &*scene : nullptr);
}

int run_run(const std::vector<std::string>& args) {
  check_combinations(args);
  const auto scenes = positionals(args, kRunValued);
  if (scenes.size() != 1) {
    throw InputError("expected one scene file, got " + std::to_string(scenes.size()) +
                     "; usage: rotorlab run SCENE.yaml -o DIR [options]");
  }
  RenderJob job;
  job.out_dir = required_out_dir(args, "trajectory.csv and video.mp4");
  Scene scene = load_checked_scene(scenes[0], "run");
  apply_simulation_overrides(args, scene);
  const TrajectoryFormat format = trajectory_format(args);
  job.settings = settings_from_scene(scene);
  apply_render_overrides(job.settings, args);  // bad render options fail before simulating
  check_panels_fit(&scene, job.settings, args);
  job.airframe = scene.airframe;
  const OutputFolderLock lock = prepare_output_folder(job.out_dir);
  SimulateOptions simulate_options;
  simulate_options.stop = &InterruptSignals::stop();
  SimulationResult sim = simulate(scene, simulate_options);
  const std::vector<std::string> written = write_trajectory_files(sim.trajectory, job.out_dir, format);
  for (const std::string& file : written) std::printf("wrote %s (%zu rows)\n", file.c_str(), sim.trajectory.rows());
  const std::string& csv = written.front();
  if (sim.diverged && sim.trajectory.rows() < kMinRowsToDraw) {  // exit 3 as documented, not a crash or 2
    std::fprintf(stderr, "rotorlab run: %s after %zu logged rows: nothing to plot or render\n", sim.message.c_str(),
                 sim.trajectory.rows());
    return kExitDiverged;
  }
  if (sim.diverged) std::fprintf(stderr, "rotorlab run: %s; rendering the rows up to then\n", sim.message.c_str());
  const int checks = sim.diverged ? 0 : report_flight_checks("run", scene, sim.trajectory, has_flag(args, "--strict"));
  if (!has_flag(args, "--no-plots")) write_plots(scene, job.settings.title, sim.trajectory, job.out_dir);
  const TrajectorySampler trajectory(std::move(sim.trajectory), csv);  // not copied: a long flight's table is large
  job.trajectory = &trajectory;
  const std::string title = hud_title(job.settings, scenes[0], csv);
  const int code = render_with(job, args, title, &scene);
  if (code != kExitOk) return code;
  if (has_flag(args, "--export")) write_replay(job.settings, job.airframe, trajectory, title, job.out_dir, true, has_flag(args, "--quiet"));
  return sim.diverged ? kExitDiverged : checks;
}

const bool kRenderRegistered =
    register_command({"render", kRenderUsage, kRenderValued, kRenderSwitches, render_help(), &run_render,
                      {"--trajectory", "--scene", "--label", "--slow"}});
const bool kRunRegistered =
    register_command({"run", kRunUsage, kRunValued, kRunSwitches, run_help(), &run_run, {"--slow"}});

}  // namespace
}  // namespace rotorlab
