#include "plot/scope_axes.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/plot_text.h"

namespace rotorlab {
namespace {

// PLplot's built-in line styles (pllsty numbers, the legend's samples): 1 continuous, 2 short dashes (every
// reference, command and limit), and for the state curves one style per colour, so two curves on one axis
// differ in dash as well as in hue (read in grey print and by colour-blind viewers alike).
constexpr int kSolidStyle = 1, kDashedStyle = 2;
constexpr int kStateStyles[] = {1, 4, 5, 7, 8, 6};

int state_style(int color) {
  constexpr int n = static_cast<int>(sizeof(kStateStyles) / sizeof(kStateStyles[0]));
  return kStateStyles[((color % n) + n) % n];
}

// PLplot's own patterns of those styles (marks and spaces in micrometres, plsdef.c), drawn scaled with the
// line width so thick lines still read as dashed.
struct DashPattern {
  std::vector<PLINT> mark, space;
};
DashPattern builtin_pattern(int style) {
  switch (style) {
    case 2: return {{1000}, {1000}};
    case 4: return {{2000}, {1000}};
    case 5: return {{2500, 1000}, {1000, 1000}};
    case 6: return {{2000, 1000}, {2000, 1000}};
    case 7: return {{1000, 1500, 2000}, {1000, 1500, 2000}};
    case 8: return {{1000, 1500, 2000}, {1000, 1000, 1000}};
    default: return {};
  }
}

struct LegendEntry {
  std::string text;
  int color = kColorInk;
  int line_style = kSolidStyle;  // pllsty number of the sample line
};

bool has_dashed(const ScopeData& data) {
  return !data.dashed_label.empty() && std::any_of(data.series.begin(), data.series.end(),
                                                   [](const Series& s) { return s.kind == LineKind::kDashed; });
}

// Line entries for the labelled series. Panels (compact) add one entry per kind of dashed line, named
// in words ("reference", "desired", "commanded") beside a dashed sample, not a cryptic "- - ref"; figures
// say it on the title line instead (dashed_note), keeping the legend short.
std::vector<LegendEntry> legend_entries(const ScopeData& data, const PlotStyle& style) {
  std::vector<LegendEntry> entries;
  for (const Series& s : data.series) {
    if (!s.label.empty()) entries.push_back({s.label, series_color(style, s.color), state_style(s.color)});
  }
  if (!style.compact) return entries;
  if (has_dashed(data)) entries.push_back({data.dashed_label, kColorInk, kDashedStyle});
  if (!data.limits.empty()) entries.push_back({data.limits.front().label, kColorLimit, kDashedStyle});
  return entries;
}

// "dashed: reference", "dashed: commanded, red dashed: limits" (figures only).
std::string dashed_note(const ScopeData& data) {
  std::string note;
  if (has_dashed(data)) note = "dashed: " + data.dashed_label;
  if (!data.limits.empty()) note += (note.empty() ? "" : ", ") + std::string("red dashed: ") + data.limits.front().label;
  return note;
}

// Legend columns that fit the plot width. pllegend gives every column the width of the widest entry:
// the line sample (plot_width = 5 % of the plot width) plus about 5.4 character heights of offsets and
// 0.6 per character of text (measured on the cairo output).
int legend_columns(const std::vector<LegendEntry>& entries, double area_px, double text_ch_px) {
  size_t longest = 1;
  for (const auto& e : entries) longest = std::max(longest, e.text.size());
  const double entry_px = 0.05 * area_px + text_ch_px * (5.4 + 0.6 * static_cast<double>(longest));
  const int fit = std::max(1, static_cast<int>(area_px / entry_px));
  return std::min(fit, static_cast<int>(entries.size()));
}

// Panels' legend: every entry as a short sample line and its text, packed left to right in as few rows as
// fit the plot width (pllegend gives each column the widest entry's width: "x", "y", "z", "reference" took
// four rows, half a 640x360 frame's panel). Widths in pixels, text about 0.65 character heights a character
// (measured on the cairo output).
struct PackedEntry {
  double x_px = 0.0;
  int row = 0;
};
constexpr double kSampleCh = 2.0, kSampleGapCh = 0.4, kEntryGapCh = 1.2, kLegendRowCh = 1.6, kTextCh = 0.65;
double entry_width_px(const LegendEntry& e, double text_ch_px) {
  return text_ch_px * (kSampleCh + kSampleGapCh + kTextCh * static_cast<double>(e.text.size()));
}
std::vector<PackedEntry> pack_legend(const std::vector<LegendEntry>& entries, double area_px, double text_ch_px) {
  std::vector<PackedEntry> packed;
  double x = 0.0;
  int row = 0;
  for (const LegendEntry& e : entries) {
    const double w = entry_width_px(e, text_ch_px);
    if (x > 0.0 && x + w > area_px) {
      x = 0.0;
      ++row;
    }
    packed.push_back({x, row});
    x += w + kEntryGapCh * text_ch_px;
  }
  return packed;
}
int packed_rows(const std::vector<PackedEntry>& packed) { return packed.empty() ? 0 : packed.back().row + 1; }

// Dashed lines are this share of the solid width, so the solid line shows on both sides of them.
constexpr double kDashedWidthShare = 0.6;
constexpr int kDashedPointSpacingPx = 4;
// Where plbox puts the time axis's numeric labels (character heights below the axis), and the gap (in
// character heights) left between the panels' "t [s]" and the axis's first label.
constexpr double kTickLabelDisp = 1.5;
constexpr double kPanelTimeLabelGap = 1.2;

// `style` a pllsty number; its pattern grows with the line (2x PLplot's at width 1).
void set_line(int style, double width) {
  plwidth(width);
  DashPattern p = builtin_pattern(style);
  if (p.mark.empty()) {
    pllsty(1);
    return;
  }
  for (PLINT& m : p.mark) m = static_cast<PLINT>(m * 2.0 * width);
  for (PLINT& g : p.space) g = static_cast<PLINT>(g * 2.0 * width);
  plstyl(static_cast<PLINT>(p.mark.size()), p.mark.data(), p.space.data());
}

void draw_legend(const std::vector<LegendEntry>& entries, int columns, double line_width, double text_scale) {
  const int n = static_cast<int>(entries.size());
  const int rows = (n + columns - 1) / columns;
  std::vector<PLINT> opts, text_colors, line_colors, line_styles(n, 1);
  std::vector<PLFLT> line_widths(n, line_width);
  std::vector<const char*> texts;
  for (const auto& e : entries) {
    opts.push_back(PL_LEGEND_LINE);
    text_colors.push_back(kColorInk);
    line_colors.push_back(e.color);
    texts.push_back(e.text.c_str());
  }
  for (int i = 0; i < n; ++i) line_styles[i] = entries[i].line_style;
  PLFLT w = 0, h = 0;
  pllegend(&w, &h, PL_LEGEND_ROW_MAJOR, PL_POSITION_TOP | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.0, 0.01,
           0.05, kColorBackground, kColorInk, 1, rows, columns, n, opts.data(), 0.7, text_scale, 1.6, 0.0,
           text_colors.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, line_colors.data(),
           line_styles.data(), line_widths.data(), nullptr, nullptr, nullptr, nullptr);
}

// The packed legend in the strip of `rows` rows just above `area` (pixels, top-left origin).
void draw_packed_legend(const PlplotStream& stream, const std::vector<LegendEntry>& entries,
                        const std::vector<PackedEntry>& packed, const PixelRect& area, double text_ch_px,
                        double text_scale, double line_width) {
  const double W = stream.width_px(), H = stream.height_px();
  const double row_px = kLegendRowCh * text_ch_px, strip_px = row_px * packed_rows(packed);
  plvpor(area.x / W, (area.x + area.width) / W, 1.0 - area.y / H, 1.0 - (area.y - strip_px) / H);
  plwind(0.0, area.width, strip_px, 0.0);  // pixels, y down from the strip's top
  plschr(0.0, text_scale);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = (packed[i].row + 0.5) * row_px, x = packed[i].x_px;
    plcol0(entries[i].color);
    set_line(entries[i].line_style, 1.0);  // the dashes of a thin line: two or three fit in the short sample
    plwidth(line_width);
    PLFLT xs[2] = {x, x + kSampleCh * text_ch_px}, ys[2] = {y, y};
    plline(2, xs, ys);
    pllsty(1);
    plcol0(kColorInk);
    plptex(x + (kSampleCh + kSampleGapCh) * text_ch_px, y, 1.0, 0.0, 0.0, plplot_literal(entries[i].text).c_str());
  }
  plschr(0.0, 1.0);
}

void draw_series(const std::vector<double>& t_s, const Series& s, const PlotStyle& style, int area_width_px) {
  const bool solid = s.kind == LineKind::kSolid;
  plcol0(solid ? series_color(style, s.color) : series_dark_color(style, s.color));
  set_line(solid ? state_style(s.color) : kDashedStyle, style.line_width);  // dashes as on a full-width line
  if (!solid) plwidth(kDashedWidthShare * style.line_width);
  // Two points per pixel column are all a solid line can show. PLplot's svg driver writes every segment
  // of a dashed line as its own element: dashed lines (references and the patterned states) get a point
  // every kDashedPointSpacingPx (still several per dash), which keeps a figure's SVG small.
  const bool patterned = !solid || state_style(s.color) != kSolidStyle;
  const size_t buckets = static_cast<size_t>(patterned ? area_width_px / (2 * kDashedPointSpacingPx) : area_width_px);
  std::vector<double> t, y;
  decimate_min_max(t_s, s.y, std::max<size_t>(1, buckets), &t, &y);
  plline(static_cast<PLINT>(t.size()), t.data(), y.data());
}

// A 1-2-5 tick step giving at most `max_ticks` intervals over `span` (PLplot's automatic choice only
// looks at the range, not at how many pixels the axis has, and crowds small panels).
double tick_step(double span, int max_ticks) {
  const double raw = span / std::max(1, max_ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

// Viewport on `area` (pixels, top-left origin) with world coordinates t x y.
void set_plot_window(const PlplotStream& stream, const PixelRect& area, double t0_s, double t1_s, double y_min,
                     double y_max) {
  const double W = stream.width_px(), H = stream.height_px();
  plvpor(area.x / W, (area.x + area.width) / W, 1.0 - (area.y + area.height) / H, 1.0 - area.y / H);
  plwind(t0_s, t1_s, y_min, y_max);
}

// PLplot's own switch to an exponent (pldprec with digmax unset): the most significant digit of the axis's
// largest |value| below 10^-1, or 10^4 and above (measured on this PLplot's SVG text; see the tests).
constexpr int kPlainDigitMin = -1, kPlainDigitMax = 3;
constexpr int kMinPrefixExponent = -12, kMaxPrefixExponent = 12;

std::string si_prefix(int exponent) {
  switch (exponent) {
    case -12: return "p";
    case -9: return "n";
    case -6: return "\u00b5";
    case -3: return "m";
    case 3: return "k";
    case 6: return "M";
    case 9: return "G";
    case 12: return "T";
    default: return "";
  }
}

// Degrees are not SI: "mdeg" would be read as a typo, so they carry the power of ten instead.
bool takes_si_prefix(const std::string& unit) { return !unit.empty() && unit.rfind("deg", 0) != 0; }

// The y label, or only its "[unit]" when the whole label would run past the axes (a short panel), or
// nothing: a label is never drawn cut off. Width about 0.62 character heights per character (this font).
std::string fitted_y_label(const std::string& label, int area_height_px, double char_px) {
  const auto fits = [&](const std::string& text) {
    size_t chars = 0;
    for (const char c : text) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80 && c != '#';
    return 0.62 * char_px * static_cast<double>(chars) <= area_height_px;
  };
  if (fits(label)) return label;
  const size_t open = label.rfind(" [");
  if (open != std::string::npos && fits(label.substr(open + 1))) return label.substr(open + 1);
  return "";
}

}  // namespace

void decimate_min_max(const std::vector<double>& t, const std::vector<double>& y, size_t buckets,
                      std::vector<double>* t_out, std::vector<double>* y_out) {
  const size_t n = std::min(t.size(), y.size());
  t_out->clear();
  y_out->clear();
  if (buckets == 0 || n <= 2 * buckets) {
    t_out->assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    y_out->assign(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
    return;
  }
  for (size_t b = 0; b < buckets; ++b) {
    const size_t begin = b * n / buckets, end = (b + 1) * n / buckets;
    size_t lo = begin, hi = begin;
    for (size_t k = begin; k < end; ++k) {
      if (y[k] < y[lo]) lo = k;
      if (y[k] > y[hi]) hi = k;
    }
    for (size_t k : {std::min(lo, hi), std::max(lo, hi)}) {
      t_out->push_back(t[k]);
      y_out->push_back(y[k]);
    }
  }
}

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
  const double min_span = std::max(data.flat_span, 0.1 * std::max(std::fabs(lo), std::fabs(hi)));
  const double pad = span < min_span ? 0.5 * min_span : 0.06 * span;
  *y_min = lo - pad;
  *y_max = hi + pad;
}

AxisUnit axis_unit(double y_min, double y_max, const std::string& unit) {
  const double largest = std::max(std::fabs(y_min), std::fabs(y_max));
  if (!(largest > 0.0) || !std::isfinite(largest)) return {1.0, unit};
  const int digit = static_cast<int>(std::floor(std::log10(largest)));
  if (digit >= kPlainDigitMin && digit <= kPlainDigitMax) return {1.0, unit};
  // Engineering exponent: the scaled values' largest magnitude lies in [1, 1000).
  const int exponent = std::clamp(3 * static_cast<int>(std::floor(digit / 3.0)), kMinPrefixExponent, kMaxPrefixExponent);
  const double factor = std::pow(10.0, -exponent);
  const std::string prefix = si_prefix(exponent);
  if (takes_si_prefix(unit)) return {factor, prefix + unit};
  const std::string power = "10#u" + std::to_string(exponent) + "#d";
  return {factor, unit.empty() ? power : power + " " + unit};
}

double apply_axis_unit(ScopeData* data) {
  // "torque [N·m]" -> quantity "torque", unit "N·m"; a label without brackets has no unit.
  std::string quantity = data->y_label, unit;
  const size_t open = quantity.rfind(" [");
  if (open != std::string::npos && quantity.back() == ']') {
    unit = quantity.substr(open + 2, quantity.size() - open - 3);
    quantity.resize(open);
  }
  double y_min = 0, y_max = 0;
  scope_y_range(*data, &y_min, &y_max);
  const AxisUnit axis = axis_unit(y_min, y_max, unit);
  if (axis.factor == 1.0) return 1.0;
  for (Series& s : data->series) {
    for (double& v : s.y) v *= axis.factor;
  }
  for (LimitLine& l : data->limits) l.y *= axis.factor;
  data->flat_span *= axis.factor;
  data->y_label = quantity + " [" + axis.unit + "]";
  return axis.factor;
}

PixelRect draw_scope(const PlplotStream& stream, const ScopeData& data, const PixelRect& frame, double t0_s,
                     double t1_s, bool with_curves) {
  const PlotStyle& style = stream.style();
  const double ch = style.char_height_px;
  const std::vector<LegendEntry> entries = legend_entries(data, style);
  const double text_scale = style.compact ? 0.85 : 0.9;
  const double left = (style.compact ? 6.0 : 7.6) * ch, right = (style.compact ? 1.2 : 2.2) * ch;
  const int columns = legend_columns(entries, frame.width - left - right, ch * text_scale);
  const std::vector<PackedEntry> packed = pack_legend(entries, frame.width - left - right, ch * text_scale);
  const int rows = style.compact ? packed_rows(packed)
                                 : entries.empty() ? 0 : (static_cast<int>(entries.size()) + columns - 1) / columns;

  // Margins in pixels: tick labels and the y label on the left, title and legend rows on top.
  const double bottom = (style.compact ? 2.9 : 4.1) * ch;
  const double top = style.compact ? 0.6 * ch + kLegendRowCh * ch * text_scale * rows
                                   : 2.6 * ch + 1.75 * ch * text_scale * rows;
  PixelRect area;
  area.x = frame.x + static_cast<int>(std::lround(left));
  area.y = frame.y + static_cast<int>(std::lround(top));
  area.width = std::max(1, frame.width - static_cast<int>(std::lround(left + right)));
  area.height = std::max(1, frame.height - static_cast<int>(std::lround(top + bottom)));
  // A frame too small for the margins still gets an axes box inside it (cramped, but never outside).
  area.x = std::min(area.x, frame.x + frame.width - 1);
  area.y = std::min(area.y, frame.y + frame.height - 1);
  area.width = std::min(area.width, frame.x + frame.width - area.x);
  area.height = std::min(area.height, frame.y + frame.height - area.y);

  double y_min = 0, y_max = 0;
  scope_y_range(data, &y_min, &y_max);
  set_plot_window(stream, area, t0_s, t1_s, y_min, y_max);
  const double x_tick = tick_step(t1_s - t0_s, static_cast<int>(area.width / (4.5 * ch)));
  const double y_tick = tick_step(y_max - y_min, static_cast<int>(area.height / (2.2 * ch)));

  pllsty(1);
  plcol0(kColorGrid);
  plwidth(1.0);
  plbox("g", x_tick, 0, "g", y_tick, 0);
  for (const LimitLine& l : data.limits) {
    plcol0(kColorLimit);
    set_line(kDashedStyle, style.line_width * 0.8);
    PLFLT xs[2] = {t0_s, t1_s}, ys[2] = {l.y, l.y};
    plline(2, xs, ys);
  }
  if (with_curves) {
    // Solid lines first, then the dashed ones over them, thinner and darker: a reference hidden under
    // its state still shows as dark dashes inside the coloured line.
    for (LineKind kind : {LineKind::kSolid, LineKind::kDashed}) {
      for (const Series& s : data.series) {
        if (s.kind == kind) draw_series(data.t_s, s, style, area.width);
      }
    }
  }
  pllsty(1);
  plcol0(kColorInk);
  plwidth(style.axis_width);
  plbox("bcnst", x_tick, 2, "bcnstv", y_tick, 2);
  if (!style.compact) {
    plmtex("b", 3.0, 0.5, 0.5, data.x_label.c_str());
    plschr(0.0, 1.2);
    const double title_disp = 0.8 + 1.55 * text_scale * rows;
    plmtex("t", title_disp, 0.0, 0.0, data.title.c_str());
    plschr(0.0, 0.85);
    plmtex("t", title_disp * 1.2 / 0.85, 1.0, 1.0, dashed_note(data).c_str());
    plschr(0.0, 1.0);
  }
  plmtex("l", style.compact ? 4.6 : 6.4, 0.5, 0.5, fitted_y_label(data.y_label, area.height, ch).c_str());
  if (style.compact) {
    // Panels have no row to spare under the tick labels: the time label goes into the empty corner
    // left of the time axis's first label, on the same line.
    plmtex("b", kTickLabelDisp, -kPanelTimeLabelGap * ch / area.width, 1.0, "t [s]");
  }
  if (!entries.empty() && style.compact) {
    draw_packed_legend(stream, entries, packed, area, ch * text_scale, text_scale, style.line_width);
  } else if (!entries.empty()) {
    draw_legend(entries, columns, style.line_width, text_scale);
  }
  // Back to the data coordinates (the legend may move the viewport), for callers' annotations.
  set_plot_window(stream, area, t0_s, t1_s, y_min, y_max);
  return area;
}

void draw_page_title(const PlplotStream& stream, const std::string& title, double px, double center_y_px) {
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(kColorInk);
  plschr(stream.char_mm(px), 1.0);
  plptex(0.5, 1.0 - center_y_px / stream.height_px(), 1.0, 0.0, 0.5, plplot_literal(title).c_str());
  plschr(stream.char_mm(stream.style().char_height_px), 1.0);
}

}  // namespace rotorlab
