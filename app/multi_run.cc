#include "app/multi_run.h"

#include <cstdio>
#include <utility>

#include "app/command.h"
#include "app/render_setup.h"
#include "app/scene_loading.h"
#include "app/trajectory_import.h"
#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "plot/run_comparison.h"
#include "plot/scope_panels.h"
#include "render/overlay/hud_overlay.h"
#include "render/overlay/run_legend.h"
#include "render/settings/render_overrides.h"
#include "render/view/airframe_model.h"
#include "sim/loader/scene_document.h"

namespace rotorlab {
namespace {

std::string span_text(const TrajectorySampler& t) {
  return "[" + format_number(t.start_s()) + ", " + format_number(t.end_s()) + "] s";
}

// A pane's rectangle as the view an overlay (its HUD) is placed in.
class FixedView : public FrameOverlay {
 public:
  explicit FixedView(PixelRect rect) : rect_(rect) {}
  PixelRect view_rect(int, int) const override { return rect_; }
  void draw(double, Image&) const override {}

 private:
  PixelRect rect_;
};

}  // namespace

std::string default_run_label(const std::string& csv, const std::string& scene_file, const RenderSettings& settings) {
  if (!settings.title.empty() || !scene_file.empty()) return hud_title(settings, scene_file, csv);
  return run_label_from_csv(csv);
}

std::vector<RunInput> load_runs(const std::vector<std::string>& args) {
  const std::vector<std::string> csvs = flag_values(args, "--trajectory");
  const std::vector<std::string> scenes = flag_values(args, "--scene");
  const std::vector<std::string> labels = flag_values(args, "--label");
  if (csvs.size() > kMaxRuns) {
    throw InputError("--trajectory given " + std::to_string(csvs.size()) + " times: at most " +
                     std::to_string(kMaxRuns) + " runs in one video (split shows at most " + std::to_string(kMaxRuns) +
                     " panes, overlay " + std::to_string(kMaxRuns) + " colours)");
  }
  if (scenes.size() > 1 && scenes.size() != csvs.size()) {
    throw InputError("--scene given " + std::to_string(scenes.size()) + " times for " + std::to_string(csvs.size()) +
                     " trajectories: give one scene for all, or one per --trajectory, in the same order");
  }
  if (!labels.empty() && labels.size() != csvs.size()) {
    throw InputError("--label given " + std::to_string(labels.size()) + " times for " + std::to_string(csvs.size()) +
                     " trajectories: give one per --trajectory, in the same order");
  }
  std::vector<RunInput> runs;
  for (size_t i = 0; i < csvs.size(); ++i) {
    RunInput r;
    r.csv = csvs[i];
    r.trajectory = std::make_unique<TrajectorySampler>(import_for_drawing(r.csv, has_flag(args, "--ned")), r.csv);
    if (!scenes.empty()) {
      r.scene_file = scenes.size() == 1 ? scenes[0] : scenes[i];
      r.scene = load_checked_scene(r.scene_file, "render", &r.trajectory->table().columns());
      r.settings = settings_from_scene(*r.scene);
    }
    apply_render_overrides(r.settings, args);
    r.airframe = r.scene ? r.scene->airframe : airframe_by_rotor_columns(*r.trajectory);
    r.label = labels.empty() ? default_run_label(r.csv, r.scene_file, r.settings) : labels[i];
    if (i > 0) {
      const TrajectorySampler& first = *runs[0].trajectory;
      if (r.trajectory->end_s() < first.start_s() || r.trajectory->start_s() > first.end_s()) {
        throw InputError(r.csv + ": its time span " + span_text(*r.trajectory) + " does not overlap the first run's " +
                         span_text(first) + " (" + runs[0].csv + "): runs in one video share one clock");
      }
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

std::unique_ptr<FrameOverlay> compared_panels(const std::vector<RunInput>& runs, const std::vector<std::string>& args) {
  const std::string spec = flag_value(args, "--panels", "");
  PanelLayout layout;
  std::string where = "option --panels '" + spec + "'";
  if (!spec.empty()) {
    layout = parse_panels_option(spec, "--panels");
  } else if (runs[0].scene && scene_root(*runs[0].scene).has("panels")) {
    const YamlSection section = scene_root(*runs[0].scene).child("panels");
    layout = read_panel_layout(section);
    where = section.where();
  } else {
    return nullptr;
  }
  std::vector<ComparedRun> compared;
  for (const RunInput& r : runs) compared.push_back({r.label, &r.trajectory->table()});
  return make_compared_scope_panels(layout, compared, where, runs[0].settings.width_px, runs[0].settings.height_px,
                                    runs[0].settings.start_s, runs[0].settings.end_s);
}

MultiRunJob multi_run_job(const std::vector<RunInput>& runs, const std::string& layout, int width_px, int height_px,
                          const FrameOverlay* panels) {
  MultiRunJob job;
  if (layout == "overlay") {
    std::vector<LegendEntry> legend;
    for (size_t i = 0; i < runs.size(); ++i) legend.push_back({runs[i].label, run_color(i)});
    RunView view;
    view.trajectory = runs[0].trajectory.get();
    view.airframe = runs[0].airframe;
    view.settings = runs[0].settings;
    view.settings.run_color_rgb = run_color(0);
    view.label = runs[0].label;
    for (size_t i = 1; i < runs.size(); ++i) {
      OverlayRun c{runs[i].trajectory.get(), runs[i].airframe, runs[i].settings, runs[i].label};
      c.settings.run_color_rgb = run_color(i);
      // The world, its axes and the waypoints are the first run's: drawn once.
      c.settings.world.clear();
      c.settings.world_axes = false;
      c.settings.reference_path = false;
      view.companions.push_back(std::move(c));
    }
    job.views.push_back(std::move(view));
    job.overlays.push_back(std::make_unique<RunLegend>(std::move(legend), std::vector<PixelRect>{}, panels));
    std::string title;
    for (const RunInput& r : runs) title += (title.empty() ? "" : " vs ") + r.label;
    std::vector<HudRun> rows;  // one HUD row per run: its label in its colour, its altitude and speed
    for (size_t i = 0; i < runs.size(); ++i) {
      const Eigen::Vector3d c = (0.6 * run_color(i) + Eigen::Vector3d::Constant(0.4)) * 255.0;  // lighter: on the dark box
      rows.push_back({runs[i].label, runs[i].trajectory.get(), Rgba{uint8_t(c.x()), uint8_t(c.y()), uint8_t(c.z()), 255}});
    }
    job.overlays.push_back(make_hud_overlay(runs[0].settings, *runs[0].trajectory, title, panels, std::move(rows)));
    return job;
  }
  job.layout = runs.size() == 2 ? ViewLayout::kColumns : ViewLayout::kGrid;
  for (size_t i = 0; i < runs.size(); ++i) {
    RunView v;
    v.trajectory = runs[i].trajectory.get();
    v.airframe = runs[i].airframe;
    v.settings = runs[i].settings;
    v.settings.run_color_rgb = run_color(i);
    job.views.push_back(std::move(v));
  }
  const PixelRect area = panels ? panels->view_rect(width_px, height_px) : PixelRect{0, 0, width_px, height_px};
  const std::vector<PixelRect> panes = view_viewports(job.views, job.layout, area);
  for (size_t i = 0; i < runs.size(); ++i) {
    auto pane = std::make_unique<FixedView>(panes[i]);
    const Scene* scene = runs[i].scene ? &*runs[i].scene : nullptr;
    job.overlays.push_back(make_hud_overlay(runs[i].settings, *runs[i].trajectory, runs[i].label, pane.get(), {},
                                            hud_warnings(scene, runs[i].trajectory->table())));
    job.overlays.push_back(std::move(pane));
  }
  return job;  // each pane's HUD title is its label; its trail has the run's colour
}

}  // namespace rotorlab
