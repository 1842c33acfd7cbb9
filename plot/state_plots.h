#pragma once
// State plots after a run: one figure per scope group (position vs reference, attitude vs desired,
// velocity, body rates, rotor speeds real/commanded with saturation limits, thrust, torques, planar
// pitch) plus one overview sheet with every drawn group, as PNG and SVG (or PDF), drawn with PLplot
// (PNG and PDF through cairo; SVG through PLplot's svg driver, which keeps text as <text>).
// Works from any trajectory CSV: groups whose columns are missing are skipped and reported.
// Not thread-safe with other PLplot users (see plot/plplot_stream.h): draws one figure at a time.
#include <string>
#include <vector>

#include "core/stop_request.h"
#include "plot/plot_groups.h"
#include "sim/spec/scene.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct PlotOptions {
  std::string title;                  // sheet title (render.title, else scene file and airframe); empty: "Trajectory"
  RotorLimits rotor_limits;           // saturation limits drawn on the rotor plot (optional)
  int figure_width_px = 1600;         // one group's figure; the sheet's cells are scaled from it
  int figure_height_px = 900;
  std::string vector_format = "svg";  // "svg", "pdf", or "" for PNG only
  // Polled before each figure (app/ sets it on Ctrl-C): writing stops with Interrupted; every figure
  // already written is whole, the one being drawn is dropped.
  const StopRequest* stop = nullptr;
};

// The files a figure is written as: PNG through cairo, and the vector copy ("svg": PLplot's own driver,
// text stays text; "pdf": cairo; "": none). Throws std::invalid_argument for another format.
struct FigureOutput {
  std::string driver;
  std::string extension;  // ".png"
};
std::vector<FigureOutput> figure_outputs(const std::string& vector_format);

// Title and rotor limits (the extreme min/max over the rotors) taken from a scene. The title is
// `render_title` (the scene's render.title, read by the caller through its render settings: plot/ links
// no renderer) when set, else "<scene file> (<airframe>)".
PlotOptions plot_options_for(const Scene& scene, const std::string& render_title);

struct SkippedGroup {
  std::string group;
  std::string reason;  // "no column vx, vy, vz"
};

struct PlotReport {
  std::vector<std::string> groups;   // drawn, in order
  std::vector<std::string> files;    // every file written (full paths)
  std::vector<SkippedGroup> skipped;
};

// Writes out_dir/<group>.png (+ .svg/.pdf) for each drawn group and out_dir/overview.png (+ vector).
// Creates out_dir. Writes nothing if no group can be drawn. Each file appears under its final name only
// once complete. Throws std::invalid_argument for a bad vector_format, std::runtime_error on write errors.
PlotReport write_state_plots(const TrajectoryTable& table, const PlotOptions& options, const std::string& out_dir);

// One sheet of scopes (two columns under options.title) as path_stem.png (+ .svg/.pdf); returns the files.
std::vector<std::string> write_scope_sheet(const std::vector<ScopeData>& cells, const PlotOptions& options,
                                           const std::string& path_stem);

// What `rotorlab run` writes after simulating `scene`: run_dir/plots/ with the state figures (title and
// rotor limits from the scene), the ground-effect model figure for a scene with ground effect
// (plot/ground_effect_figure.h) and the step report (step_response.txt/.csv/.json, step_<channel>.png).
// The report's files list includes the step files.
PlotReport write_run_plots(const Scene& scene, const std::string& render_title, const TrajectoryTable& table,
                           const std::string& run_dir, const StopRequest* stop = nullptr);

}  // namespace rotorlab
