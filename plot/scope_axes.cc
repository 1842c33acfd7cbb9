#include "plot/scope_axes.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorlab {
namespace {

struct LegendEntry {
  std::string text;
  int color = kColorInk;
  LineKind kind = LineKind::kSolid;
  bool limit = false;
};

std::vector<LegendEntry> legend_entries(const ScopeData& data) {
  std::vector<LegendEntry> entries;
  for (const Series& s : data.series) {
    if (!s.label.empty()) entries.push_back({s.label, series_color(s.color), s.kind, false});
  }
  const bool any_dashed = std::any_of(data.series.begin(), data.series.end(),
                                      [](const Series& s) { return s.kind == LineKind::kDashed; });
  if (any_dashed && !data.dashed_label.empty()) entries.push_back({data.dashed_label + " (dashed)", kColorInk, LineKind::kDashed, false});
  if (!data.limits.empty()) entries.push_back({data.limits.front().label + " (dashed)", kColorLimit, LineKind::kDashed, true});
  return entries;
}

// Legend columns that fit the plot width: each entry is a short line sample plus its text.
int legend_columns(const std::vector<LegendEntry>& entries, double width_px, double ch_px) {
  size_t longest = 1;
  for (const auto& e : entries) longest = std::max(longest, e.text.size());
  const double entry_px = ch_px * (5.0 + 0.8 * static_cast<double>(longest));
  const int fit = std::max(1, static_cast<int>(width_px / entry_px));
  return std::min(fit, static_cast<int>(entries.size()));
}

void set_line(LineKind kind, double width) {
  plwidth(width);
  if (kind == LineKind::kSolid) {
    pllsty(1);
  } else {
    // Dashes (micrometres on a 72 dpi page) grow with the line so thick dashed lines read as dashed.
    PLINT mark = static_cast<PLINT>(4000 * width), space = static_cast<PLINT>(2500 * width);
    plstyl(1, &mark, &space);
  }
}

void draw_legend(const std::vector<LegendEntry>& entries, int columns, double line_width) {
  const int n = static_cast<int>(entries.size());
  const int rows = (n + columns - 1) / columns;
  std::vector<PLINT> opts(n, PL_LEGEND_LINE), text_colors(n, kColorInk), line_colors, line_styles;
  std::vector<PLFLT> line_widths(n, line_width);
  std::vector<const char*> texts;
  for (const auto& e : entries) {
    line_colors.push_back(e.color);
    line_styles.push_back(1);  // pllegend only draws built-in styles: the entry text says dashed
    texts.push_back(e.text.c_str());
  }
  PLFLT w = 0, h = 0;
  pllegend(&w, &h, PL_LEGEND_ROW_MAJOR, PL_POSITION_TOP | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.0, 0.01,
           0.06, kColorBackground, kColorInk, 1, rows, columns, n, opts.data(), 0.8, 0.9, 1.6, 0.0,
           text_colors.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, line_colors.data(),
           line_styles.data(), line_widths.data(), nullptr, nullptr, nullptr, nullptr);
}

}  // namespace

void scope_y_range(const ScopeData& data, double* y_min, double* y_max) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : data.series) {
    for (double v : s.y) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  for (const LimitLine& l : data.limits) {
    lo = std::min(lo, l.y);
    hi = std::max(hi, l.y);
  }
  if (!(lo <= hi)) lo = hi = 0.0;
  // A flat signal still gets a readable span around its value.
  const double span = hi - lo;
  const double min_span = std::max(1e-3, 0.1 * std::max(std::fabs(lo), std::fabs(hi)));
  const double pad = span < min_span ? 0.5 * min_span : 0.06 * span;
  *y_min = lo - pad;
  *y_max = hi + pad;
}

PixelRect draw_scope(const PlplotStream& stream, const ScopeData& data, const PixelRect& frame, double t0_s,
                     double t1_s, bool with_curves) {
  const PlotStyle& style = stream.style();
  const double ch = style.char_height_px;
  const std::vector<LegendEntry> entries = legend_entries(data);
  const int columns = legend_columns(entries, frame.width - 9.0 * ch, ch);
  const int rows = entries.empty() ? 0 : (static_cast<int>(entries.size()) + columns - 1) / columns;

  // Margins in pixels: tick labels and the y label on the left, title and legend rows on top.
  const double left = 7.6 * ch, right = 2.2 * ch, bottom = 4.1 * ch;
  const double top = 2.6 * ch + 1.6 * ch * rows;
  PixelRect area;
  area.x = frame.x + static_cast<int>(std::lround(left));
  area.y = frame.y + static_cast<int>(std::lround(top));
  area.width = std::max(1, frame.width - static_cast<int>(std::lround(left + right)));
  area.height = std::max(1, frame.height - static_cast<int>(std::lround(top + bottom)));

  const double W = stream.width_px(), H = stream.height_px();
  plvpor(area.x / W, (area.x + area.width) / W, 1.0 - (area.y + area.height) / H, 1.0 - area.y / H);
  double y_min = 0, y_max = 0;
  scope_y_range(data, &y_min, &y_max);
  plwind(t0_s, t1_s, y_min, y_max);

  pllsty(1);
  plcol0(kColorGrid);
  plwidth(1.0);
  plbox("g", 0.0, 0, "g", 0.0, 0);
  for (const LimitLine& l : data.limits) {
    plcol0(kColorLimit);
    set_line(LineKind::kDashed, style.line_width * 0.8);
    PLFLT xs[2] = {t0_s, t1_s}, ys[2] = {l.y, l.y};
    plline(2, xs, ys);
  }
  if (with_curves) {
    for (const Series& s : data.series) {
      plcol0(series_color(s.color));
      set_line(s.kind, style.line_width);
      const PLINT n = static_cast<PLINT>(std::min(s.y.size(), data.t_s.size()));
      plline(n, data.t_s.data(), s.y.data());
    }
  }
  pllsty(1);
  plcol0(kColorInk);
  plwidth(style.axis_width);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  plmtex("b", 3.0, 0.5, 0.5, "time [s]");
  plmtex("l", 6.4, 0.5, 0.5, data.y_label.c_str());
  plschr(0.0, 1.2);
  plmtex("t", 0.75 + 1.35 * rows, 0.5, 0.5, data.title.c_str());
  plschr(0.0, 1.0);
  if (!entries.empty()) draw_legend(entries, columns, style.line_width);
  return area;
}

void draw_page_title(const PlplotStream& stream, const std::string& title, double px, double center_y_px) {
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(kColorInk);
  plschr(stream.char_mm(px), 1.0);
  plptex(0.5, 1.0 - center_y_px / stream.height_px(), 1.0, 0.0, 0.5, title.c_str());
  plschr(stream.char_mm(stream.style().char_height_px), 1.0);
}

}  // namespace rotorlab
