#pragma once
// PlplotStream: one PLplot stream (its own page, driver and output) per figure, current while it lives.
//
// PLplot is a C library with global state (a "current stream") and is NOT thread-safe. Every
// PlplotStream therefore holds one process-wide lock from construction to destruction: figures are
// drawn one at a time, and no other PLplot call may run meanwhile. Never create two in one thread at once
// (it would deadlock). The video panels only use PLplot once, when they are built, never per frame.
#include <memory>
#include <mutex>
#include <string>

#include "core/atomic_file.h"
#include "plot/plot_style.h"
#include "render/image/image.h"

namespace rotorlab {

// cmap0 slots set up by every stream (see PlotStyle).
enum PlotColor : int { kColorBackground = 0, kColorInk = 1, kColorGrid = 2, kColorLimit = 3, kColorFirstSeries = 4 };
int series_color(const PlotStyle& style, int i);  // cmap0 index for the i-th of style.series (cycled)
// cmap0 index of a darker shade of the same colour: dashed references and commands are drawn in it over
// the solid lines, so one that coincides with its state still shows as dark dashes inside the line.
int series_dark_color(const PlotStyle& style, int i);

class PlplotStream {
 public:
  // File output. `driver`: "pngcairo", "svg" (PLplot's own: text stays text) or "pdfcairo". Draws into a
  // unique temporary next to PATH (core/atomic_file.h); finish() checks that the file came out whole and
  // renames it to PATH, so a failure or a full disk never leaves a half figure under the final name.
  // Throws std::runtime_error if the file cannot be created.
  PlplotStream(const std::string& driver, const std::string& path, int width_px, int height_px,
               const PlotStyle& style);
  // Memory output (memcairo): draws over `image` in place (keeps what is there: fill it first).
  PlplotStream(Image& image, const PlotStyle& style);
  ~PlplotStream();  // ends the stream if finish() was not called (and drops a file output)
  PlplotStream(const PlplotStream&) = delete;
  PlplotStream& operator=(const PlplotStream&) = delete;

  // Ends the stream and publishes the file. Throws std::runtime_error if PLplot reported an error.
  void finish();

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  const PlotStyle& style() const { return style_; }
  // PLplot character height (mm) that makes a glyph `px` pixels tall on this page.
  double char_mm(double px) const;

 private:
  void begin(const PlotStyle& style);
  std::unique_lock<std::mutex> lock_;
  std::string driver_;
  std::unique_ptr<AtomicFile> file_;  // file output only
  int width_px_ = 0, height_px_ = 0;
  PlotStyle style_;
  bool open_ = false;
};

}  // namespace rotorlab
