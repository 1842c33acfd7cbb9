#pragma once
// ScopeData and draw_scope: one "scope" (a titled time plot with grid, legend, units) drawn with PLplot.
// The figure files, the overview sheet and the video panels all draw their axes through draw_scope, so
// they look the same.
#include <string>
#include <vector>

#include "plot/plplot_stream.h"
#include "render/image.h"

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
};

// At most 2 * buckets points of (t, y) that draw the same picture at that resolution: per bucket of
// consecutive samples, its lowest and highest point in time order (peaks and steps survive).
// Keeps figures of long 1 kHz logs light (SVG size, draw time). Returns the input when already short.
void decimate_min_max(const std::vector<double>& t, const std::vector<double>& y, size_t buckets,
                      std::vector<double>* t_out, std::vector<double>* y_out);

// y range covering every series and limit, padded so curves do not touch the frame.
void scope_y_range(const ScopeData& data, double* y_min, double* y_max);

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
