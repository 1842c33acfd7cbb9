#pragma once
// Several runs in one video: `rotorlab render --trajectory A.csv --trajectory B.csv ... [--scene S ...]
// [--label L ...] [--layout overlay|split]`.
//   overlay: every vehicle in the first run's world and camera, each airframe body and trail in its own colour
//            (render/overlay/run_legend.h run_color), a legend of the labels; the HUD shows the first run's numbers.
//   split:   2 to 4 panes (side by side for 2, 2x2 for 3 and 4), each with its own camera following its own
//            run and its own HUD titled by its label, its trail in the run's colour; every pane shows the same trajectory time.
// Scenes: none (airframes by rotor columns), one for every run, or one per run. Labels: --label (one per run),
// else the run's render.title / scene file stem, else the CSV's folder name (out/geometric/trajectory.csv ->
// "geometric") or stem. Time: the first run's span; another run whose span does not overlap it is refused,
// one that ends earlier holds its last pose. Rotor counts may differ.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run_label.h"
#include "render/overlay/frame_overlay.h"
#include "render/pipeline/render_pipeline.h"
#include "sim/spec/scene.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {

constexpr size_t kMaxRuns = 4;  // panes in split, distinct colours in overlay

struct RunInput {
  std::string csv;
  std::optional<Scene> scene;
  std::string scene_file;
  std::string label;
  std::unique_ptr<TrajectorySampler> trajectory;
  Airframe airframe;
  RenderSettings settings;
};

// The runs of the command line, checked (InputError naming the option or file): 2..kMaxRuns trajectories,
// --scene and --label counts, a time column in each, spans overlapping the first's. `settings` go through
// the command-line render overrides.
std::vector<RunInput> load_runs(const std::vector<std::string>& args);

// The label of a run without --label (see above).
std::string default_run_label(const std::string& csv, const std::string& scene_file, const RenderSettings& settings);

// The views of the job for `layout` ("overlay" | "split") and the overlays that go with them (legend, HUDs),
// which must outlive the render.
struct MultiRunJob {
  std::vector<RunView> views;
  ViewLayout layout = ViewLayout::kColumns;
  std::vector<std::unique_ptr<FrameOverlay>> overlays;
};
// `panels` (may be null: none) is the first overlay and places the 3D area; the panes and the legend go in it.
MultiRunJob multi_run_job(const std::vector<RunInput>& runs, const std::string& layout, int width_px, int height_px,
                          const FrameOverlay* panels);
// The scope panels of several runs (plot/run_comparison.h): --panels SPEC, else the first run's scene's
// panels: section, else none (nullptr).
std::unique_ptr<FrameOverlay> compared_panels(const std::vector<RunInput>& runs, const std::vector<std::string>& args);

}  // namespace rotorlab
