#include "plot/plplot_stream.h"

#include <plplot.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace rotorlab {
namespace {

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

// PLplot reports recoverable errors through plabort -> this handler (instead of printing to stderr);
// only touched while plplot_mutex() is held.
std::string& plplot_errors() {
  static std::string errors;
  return errors;
}
void record_abort(PLCHAR_VECTOR message) {
  plplot_errors() += message;
  plplot_errors() += "; ";
}

// The cairo drivers place text and pixels at 72 dots per inch.
constexpr double kDotsPerMm = 72.0 / 25.4;

// Share of each channel kept in the dark shade: dark enough to show on the full colour, still its hue.
constexpr double kDarkShade = 0.55;

Rgb darker(Rgb c) {
  auto d = [](uint8_t v) { return static_cast<uint8_t>(kDarkShade * v); };
  return {d(c.r), d(c.g), d(c.b)};
}

void set_colors(const PlotStyle& style) {
  const int series = static_cast<int>(style.series.size());
  plscmap0n(kColorFirstSeries + 2 * series);
  auto set = [](int i, Rgb c) { plscol0(i, c.r, c.g, c.b); };
  set(kColorBackground, style.background);
  set(kColorInk, style.ink);
  set(kColorGrid, style.grid);
  set(kColorLimit, style.limit);
  for (int i = 0; i < series; ++i) {
    set(kColorFirstSeries + i, style.series[i]);
    set(kColorFirstSeries + series + i, darker(style.series[i]));
  }
}

}  // namespace

int series_color(const PlotStyle& style, int i) {
  const int n = static_cast<int>(style.series.size());  // the stream's cmap0 holds exactly these after the fixed slots
  return n == 0 ? kColorInk : kColorFirstSeries + i % n;
}

int series_dark_color(const PlotStyle& style, int i) {
  const int n = static_cast<int>(style.series.size());  // the dark shades follow the n series colours
  return n == 0 ? kColorInk : kColorFirstSeries + n + i % n;
}

PlplotStream::PlplotStream(const std::string& driver, const std::string& path, int width_px, int height_px,
                           const PlotStyle& style)
    : lock_(plplot_mutex()), path_(path), tmp_path_(path + ".tmp"), width_px_(width_px), height_px_(height_px) {
  // PLplot exits the process if it cannot open its output, so check first and fail with a message.
  if (std::FILE* f = std::fopen(tmp_path_.c_str(), "wb")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("cannot write figure " + tmp_path_);
  }
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(driver.c_str());
  plsfnam(tmp_path_.c_str());
  plspage(0.0, 0.0, width_px, height_px, 0, 0);
  begin(style);
}

PlplotStream::PlplotStream(Image& image, const PlotStyle& style)
    : lock_(plplot_mutex()), width_px_(image.width), height_px_(image.height) {
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev("memcairo");
  plsmema(image.width, image.height, image.rgba.data());
  begin(style);
}

void PlplotStream::begin(const PlotStyle& style) {
  style_ = style;
  plplot_errors().clear();
  plsabort(record_abort);
  set_colors(style);
  plinit();
  open_ = true;
  pladv(0);
  plschr(char_mm(style.char_height_px), 1.0);
}

double PlplotStream::char_mm(double px) const {
  // PLplot's character height is that of a digit or capital letter (measured on the cairo output).
  return px / kDotsPerMm;
}

void PlplotStream::finish() {
  if (!open_) return;
  plend1();
  open_ = false;
  const std::string errors = plplot_errors();
  plsabort(nullptr);
  if (!errors.empty()) {
    if (!tmp_path_.empty()) std::filesystem::remove(tmp_path_);
    throw std::runtime_error("PLplot: " + errors);
  }
  if (!tmp_path_.empty()) std::filesystem::rename(tmp_path_, path_);
}

PlplotStream::~PlplotStream() {
  if (!open_) return;
  plend1();
  plsabort(nullptr);
  std::error_code ignored;
  if (!tmp_path_.empty()) std::filesystem::remove(tmp_path_, ignored);
}

}  // namespace rotorlab
