#pragma once
// ScopeData and draw_scope: one "scope" (a titled time plot with grid, legend, units) drawn with PLplot.
// The figure files, the overview sheet and the video panels all draw their axes through draw_scope, so
// they look the same.
#include <string>
#include <vector>

#include "plot/plplot_stream.h"
#include "render/image/image.h"

namespace rotorlab {

enum class LineKind { kSolid, kDashed };

struct Series {
  std::string label;      // legend text
  std::vector<double> y;  // one value per time sample, already in display units
  int color = 0;          // index into PlotStyle::series (cycled)
  LineKind kind = LineKind::kSolid;
};

struct LimitLine {
  std::string label;  // legend text ("limits"); only the first limit line is listed
  double y = 0.0;
};

struct ScopeData {
  std::string name;     // group id ("position"): file name and panel key
  std::string title;    // "Position"
  std::string y_label;  // "position [m]"
  std::vector<double> t_s;
  std::vector<Series> series;
  std::vector<LimitLine> limits;  // horizontal lines (saturation limits)
  // One legend entry (dashed, ink colour) standing for every dashed series ("reference", "commanded"),
  // so the legend stays one row; dashed series then carry no label of their own.
  std::string dashed_label;
  // Smallest y span shown, in display units: a flat signal is drawn in the middle of it. Scaled with the
  // values by apply_axis_unit, so the axis looks the same whatever the unit prefix.
  double flat_span = 1e-3;
  // The x axis's label on figures (panels always say "t [s]"): a figure over something else than time
  // (plot/ground_effect_figure: z/R) puts its x values in t_s and names them here.
  std::string x_label = "time [s]";
};

// At most 2 * buckets points of (t, y) that draw the same picture at that resolution: per bucket of
// consecutive samples, its lowest and highest point in time order (peaks and steps survive).
// Keeps figures of long 1 kHz logs light (SVG size, draw time). Returns the input when already short.
void decimate_min_max(const std::vector<double>& t, const std::vector<double>& y, size_t buckets,
                      std::vector<double>* t_out, std::vector<double>* y_out);

// y range covering every series and limit, padded so curves do not touch the frame.
void scope_y_range(const ScopeData& data, double* y_min, double* y_max);

// How a y axis spanning [y_min, y_max] in `unit` is labelled without PLplot's "(x10^n)" corner exponent.
// PLplot (5.15) switches its tick labels to an exponent when the largest |value| of the axis is below 0.1
// or at least 10^4; there the axis is rescaled to values in [1, 1000) with an SI prefix on the unit
// ("N·m" -> "mN·m", factor 1000), or, for units that take none (deg), with the power of ten in the unit
// ("10^-3 deg"). Elsewhere factor 1 and the unit unchanged.
struct AxisUnit {
  double factor = 1.0;  // displayed value = value * factor
  std::string unit;     // PLplot text (may hold #u..#d superscript escapes)
};
AxisUnit axis_unit(double y_min, double y_max, const std::string& unit);

// Applies axis_unit to `data` (y label "quantity [unit]", every series and limit, over scope_y_range)
// and returns the factor, so callers annotating in data units can scale their values the same way.
double apply_axis_unit(ScopeData* data);

// Draws `data` on the current page of `stream` inside `frame` (pixels, top-left origin; the whole
// scope including title, legend and tick labels), with the time axis [t0_s, t1_s]. Without curves,
// draws only the static layer (frame, grid, ticks, labels, legend, limit lines). Returns the
// plot area (the region inside the axes box) in pixels, and leaves PLplot's viewport on it with the
// world coordinates of the data (time [t0_s, t1_s], scope_y_range), so callers can annotate in them.
PixelRect draw_scope(const PlplotStream& stream, const ScopeData& data, const PixelRect& frame, double t0_s,
                     double t1_s, bool with_curves);

// Title over a whole page (sheets), `px` pixels tall, centred at `center_y_px` from the top.
void draw_page_title(const PlplotStream& stream, const std::string& title, double px, double center_y_px);

}  // namespace rotorlab
