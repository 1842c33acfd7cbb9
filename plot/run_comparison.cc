#include "plot/run_comparison.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/input_error.h"
#include "core/stage_hook.h"
#include "plot/plot_text.h"

namespace rotorlab {
namespace {

const Series* solid_named(const ScopeData& d, const std::string& label) {
  for (const Series& s : d.series) {
    if (s.kind == LineKind::kSolid && s.label == label) return &s;
  }
  return nullptr;
}

// The dashed series drawn in the same colour as `solid` (its reference or command), if any.
const Series* dashed_partner(const ScopeData& d, const Series& solid) {
  for (const Series& s : d.series) {
    if (s.kind == LineKind::kDashed && s.color == solid.color) return &s;
  }
  return nullptr;
}

}  // namespace

std::vector<double> resample(const std::vector<double>& ts, const std::vector<double>& ys, const std::vector<double>& at) {
  std::vector<double> out;
  out.reserve(at.size());
  for (const double t : at) {
    if (ts.empty()) {
      out.push_back(0.0);
    } else if (t <= ts.front()) {
      out.push_back(ys.front());
    } else if (t >= ts.back()) {
      out.push_back(ys.back());
    } else {
      const size_t k = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
      const double f = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
      out.push_back(ys[k - 1] + f * (ys[k] - ys[k - 1]));
    }
  }
  return out;
}

std::vector<ScopeData> compare_group(const std::string& group, const std::vector<ComparedRun>& runs,
                                     const RotorLimits& limits) {
  std::vector<GroupResult> per_run;
  for (const ComparedRun& r : runs) per_run.push_back(build_scope_group_base_units(group, *r.table, limits));
  if (runs.empty() || !per_run[0].data) return {};
  const ScopeData& first = *per_run[0].data;
  std::vector<ScopeData> cells;
  for (const Series& signal : first.series) {
    if (signal.kind != LineKind::kSolid || signal.label.empty()) continue;
    ScopeData cell;
    cell.name = group + "_" + signal.label;
    cell.title = first.title + ": " + signal.label;
    // "position [m]" -> "x [m]": the panels of a video show no title, so the axis names the signal.
    const size_t unit_at = first.y_label.rfind(" [");
    cell.y_label = signal.label + (unit_at == std::string::npos ? "" : first.y_label.substr(unit_at));
    cell.t_s = first.t_s;
    cell.flat_span = first.flat_span;
    cell.limits = first.limits;
    for (size_t i = 0; i < runs.size(); ++i) {
      if (!per_run[i].data) continue;
      const Series* s = solid_named(*per_run[i].data, signal.label);
      if (!s) continue;
      cell.series.push_back({plplot_literal(runs[i].label), resample(per_run[i].data->t_s, s->y, cell.t_s), static_cast<int>(i),
                             LineKind::kSolid});
    }
    if (const Series* ref = dashed_partner(first, signal)) {
      cell.series.push_back({"", ref->y, static_cast<int>(runs.size()), LineKind::kDashed});
      cell.dashed_label = first.dashed_label;
    }
    apply_axis_unit(&cell);  // one unit prefix for every run of the cell
    cells.push_back(std::move(cell));
  }
  return cells;
}

std::unique_ptr<FrameOverlay> make_compared_scope_panels(PanelLayout layout, const std::vector<ComparedRun>& runs,
                                                         const std::string& where, int frame_w, int frame_h,
                                                         double start_s, double end_s) {
  if (!layout.enabled || runs.empty()) return nullptr;
  std::vector<ScopeData> cells;
  for (const std::string& group : layout.groups) {
    std::vector<ScopeData> g = compare_group(group, runs, {});
    if (g.empty()) throw InputError(where + ": panel '" + group + "' cannot be drawn from " + runs[0].label);
    for (ScopeData& c : g) cells.push_back(std::move(c));
  }
  if (cells.size() > 3) cells.resize(3);  // as many panels as one run's video has at most
  layout.groups.clear();
  for (const ScopeData& c : cells) layout.groups.push_back(c.name);
  const std::string problem = panel_size_problem(layout, frame_w, frame_h);
  if (!problem.empty()) throw InputError(where + ": " + problem);
  const std::vector<double>& t = runs[0].table->column("t");
  const double t0_s = std::isnan(start_s) ? t.front() : std::clamp(start_s, t.front(), t.back());
  const double t1_s = std::isnan(end_s) ? t.back() : std::clamp(end_s, t0_s, t.back());
  return std::make_unique<ScopePanels>(layout, std::move(cells), t0_s, t1_s);
}

PlotReport write_comparison_plots(const std::vector<ComparedRun>& runs, const PlotOptions& options,
                                  const std::string& out_dir) {
  for (const ComparedRun& r : runs) {
    if (r.table->rows() == 0) throw InputError(r.label + ": the trajectory has a header but no rows: nothing to plot");
  }
  PlotReport report;
  std::filesystem::create_directories(out_dir);
  reached_stage("figures");
  for (const std::string& group : scope_figure_group_names()) {
    const std::vector<ScopeData> cells = compare_group(group, runs, options.rotor_limits);
    if (cells.empty()) {
      if (!scope_group_is_optional(group)) report.skipped.push_back({group, "the first run has none of its columns"});
      continue;
    }
    PlotOptions sheet = options;
    sheet.title = options.title + " — " + group;
    report.groups.push_back(group);
    const std::string stem = (std::filesystem::path(out_dir) / ("compare_" + group)).string();
    throw_if_stopped(options.stop);  // between sheets: every sheet already written is whole
    for (std::string& f : write_scope_sheet(cells, sheet, stem)) report.files.push_back(std::move(f));
  }
  return report;
}

}  // namespace rotorlab
