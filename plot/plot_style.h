#pragma once
// PlotStyle: the one look shared by the figure files (PNG/SVG/PDF) and the video panels, chosen to be
// readable on a projected slide: white background, thick lines, large type, light grid, and a
// colour-blind-safe palette (Okabe & Ito) so x/y/z keep the same colours in every figure.
#include <cstdint>
#include <vector>

namespace rotorlab {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct PlotStyle {
  Rgb background{255, 255, 255};
  Rgb ink{25, 25, 25};          // axes, tick labels, titles, time cursor
  Rgb grid{214, 214, 214};
  Rgb limit{200, 30, 30};       // saturation limits
  std::vector<Rgb> series;      // curve colours, cycled
  double line_width = 3.0;      // curve width (PLplot width units, about a pixel each on cairo)
  double axis_width = 1.5;
  double char_height_px = 22.0; // tick-label height; titles and labels are scaled from it
  // Video panels: no title, a short "t [s]" beside the time axis (the y label names the quantity), short legend.
  bool compact = false;
};

// Style for a figure or sheet whose single axes are about `axes_height_px` tall.
PlotStyle figure_style(int axes_height_px);
// Style for a video panel `panel_height_px` tall (smaller type, same look).
PlotStyle panel_style(int panel_height_px);

}  // namespace rotorlab
