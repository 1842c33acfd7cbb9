#include "plot/state_plots.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/input_error.h"
#include "core/stage_hook.h"
#include "plot/ground_effect_figure.h"
#include "plot/plplot_stream.h"
#include "plot/scope_axes.h"
#include "plot/step_figures.h"
#include "trajectory/step_metrics.h"

namespace rotorlab {
namespace {

void write_figure(const ScopeData& data, const PlotOptions& options, const FigureOutput& out, const std::string& path) {
  const int w = options.figure_width_px, h = options.figure_height_px;
  PlplotStream stream(out.driver, path, w, h, figure_style(h));
  draw_scope(stream, data, {0, 0, w, h}, data.t_s.front(), data.t_s.back(), true);
  stream.finish();
}

// Two columns of cells under a title band; each cell is one group's scope.
void write_sheet(const std::vector<ScopeData>& groups, const PlotOptions& options, const FigureOutput& out,
                 const std::string& path) {
  const int cell_w = options.figure_width_px * 7 / 10, cell_h = options.figure_height_px * 6 / 10;
  const int columns = groups.size() > 1 ? 2 : 1;
  const int rows = (static_cast<int>(groups.size()) + columns - 1) / columns;
  const PlotStyle style = figure_style(cell_h);
  const int title_h = static_cast<int>(3.0 * style.char_height_px);
  const int w = columns * cell_w, h = title_h + rows * cell_h;
  PlplotStream stream(out.driver, path, w, h, style);
  draw_page_title(stream, options.title.empty() ? "Trajectory" : options.title, 1.5 * style.char_height_px,
                  0.55 * title_h);
  for (size_t i = 0; i < groups.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const ScopeData& d = groups[i];
    draw_scope(stream, d, {col * cell_w, title_h + row * cell_h, cell_w, cell_h}, d.t_s.front(), d.t_s.back(), true);
  }
  stream.finish();
}

}  // namespace

std::vector<FigureOutput> figure_outputs(const std::string& vector_format) {
  std::vector<FigureOutput> out = {{"pngcairo", ".png"}};
  if (vector_format == "svg") {
    // PLplot's own svg driver writes text as <text> elements (editable, small); cairo's svgcairo turns
    // every glyph into an outline (about 1 MB per figure).
    out.push_back({"svg", ".svg"});
  } else if (vector_format == "pdf") {
    out.push_back({"pdfcairo", ".pdf"});
  } else if (!vector_format.empty()) {
    throw std::invalid_argument("plot vector format '" + vector_format + "': allowed are svg, pdf or none");
  }
  return out;
}

PlotOptions plot_options_for(const Scene& scene, const std::string& render_title) {
  PlotOptions o;
  o.title = render_title;
  if (o.title.empty()) {
    o.title = std::filesystem::path(scene.file).filename().string();
    if (!scene.airframe.name.empty()) o.title += " (" + scene.airframe.name + ")";
  }
  for (const Rotor& r : scene.airframe.rotors) {
    o.rotor_limits.min_rad_s = std::min(o.rotor_limits.min_rad_s.value_or(r.min_speed_rad_s), r.min_speed_rad_s);
    o.rotor_limits.max_rad_s = std::max(o.rotor_limits.max_rad_s.value_or(r.max_speed_rad_s), r.max_speed_rad_s);
  }
  return o;
}

PlotReport write_state_plots(const TrajectoryTable& table, const PlotOptions& options, const std::string& out_dir) {
  // Checked before any file is opened: the figures' time axes need a first and a last row.
  if (table.rows() == 0) throw InputError("the trajectory has a header but no rows: nothing to plot");
  const std::vector<FigureOutput> outs = figure_outputs(options.vector_format);
  PlotReport report;
  std::vector<ScopeData> drawn;
  for (const std::string& name : scope_figure_group_names()) {
    GroupResult g = build_scope_group(name, table, options.rotor_limits);
    if (!g.data) {
      if (scope_group_is_optional(name)) continue;
      report.skipped.push_back({name, g.skipped_reason});
      continue;
    }
    report.groups.push_back(name);
    drawn.push_back(std::move(*g.data));
  }
  if (drawn.empty()) return report;
  std::filesystem::create_directories(out_dir);
  reached_stage("figures");
  for (const FigureOutput& out : outs) {
    for (const ScopeData& d : drawn) {
      const std::string path = (std::filesystem::path(out_dir) / (d.name + out.extension)).string();
      throw_if_stopped(options.stop);
      write_figure(d, options, out, path);
      report.files.push_back(path);
    }
    const std::string sheet = (std::filesystem::path(out_dir) / ("overview" + out.extension)).string();
    throw_if_stopped(options.stop);
    write_sheet(drawn, options, out, sheet);
    report.files.push_back(sheet);
  }
  return report;
}

std::vector<std::string> write_scope_sheet(const std::vector<ScopeData>& cells, const PlotOptions& options,
                                           const std::string& path_stem) {
  std::vector<std::string> files;
  for (const FigureOutput& out : figure_outputs(options.vector_format)) {
    files.push_back(path_stem + out.extension);
    write_sheet(cells, options, out, files.back());
  }
  return files;
}

PlotReport write_run_plots(const Scene& scene, const std::string& render_title, const TrajectoryTable& table,
                           const std::string& run_dir, const StopRequest* stop) {
  const std::string dir = (std::filesystem::path(run_dir) / "plots").string();
  PlotOptions options = plot_options_for(scene, render_title);
  options.stop = stop;
  PlotReport report = write_state_plots(table, options, dir);
  for (std::string& file : write_ground_effect_figure(scene, table, options, dir)) report.files.push_back(std::move(file));
  if (step_channels(table).empty()) return report;
  for (std::string& file : write_step_report(table, analyze_steps(table), dir)) report.files.push_back(std::move(file));
  return report;
}

}  // namespace rotorlab
