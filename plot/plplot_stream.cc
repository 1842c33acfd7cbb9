#include "plot/plplot_stream.h"

#include <plplot.h>

#include <cctype>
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

// Whether the file a driver wrote ends as its format must: PNG's IEND chunk, SVG's closing tag, PDF's %%EOF.
bool ends_complete(const std::string& path, const std::string& driver) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char tail[64] = {};
  size_t n = 0;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    const long from = size > 64 ? size - 64 : 0;
    if (std::fseek(f, from, SEEK_SET) == 0) n = std::fread(tail, 1, sizeof tail, f);
  }
  std::fclose(f);
  std::string end(tail, n);
  if (driver == "pngcairo") {
    static const char kIend[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xae', '\x42', '\x60', '\x82'};
    return end.size() >= sizeof kIend && end.compare(end.size() - sizeof kIend, sizeof kIend, kIend, sizeof kIend) == 0;
  }
  while (!end.empty() && std::isspace(static_cast<unsigned char>(end.back()))) end.pop_back();
  const std::string closing = driver == "svg" ? "</svg>" : driver == "pdfcairo" ? "%%EOF" : "";
  return end.size() >= closing.size() && end.compare(end.size() - closing.size(), closing.size(), closing) == 0;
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
    : lock_(plplot_mutex()), driver_(driver), width_px_(width_px), height_px_(height_px) {
  // PLplot exits the process if it cannot open its output: the temporary is created here first, so a
  // folder that cannot be written fails with a message.
  file_ = std::make_unique<AtomicFile>(path);
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(driver.c_str());
  plsfnam(file_->temporary_path().c_str());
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
    file_.reset();
    throw std::runtime_error("PLplot: " + errors);
  }
  if (!file_) return;
  // PLplot's drivers ignore failed writes (a full disk): the file must end as its format ends.
  if (!ends_complete(file_->temporary_path(), driver_)) {
    const std::string path = file_->path();
    file_.reset();
    throw std::runtime_error(path + ": cannot write it: the figure came out truncated (disk full?); nothing "
                             "was written");
  }
  file_->commit_written_by_name();
}

PlplotStream::~PlplotStream() {
  if (!open_) return;
  plend1();
  plsabort(nullptr);
}

}  // namespace rotorlab
