#include "render/overlay/hud_overlay.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "render/overlay/font_file.h"

namespace rotorlab {
namespace {

const Rgba kPanel{10, 14, 22, 150};      // dark, ~60% opaque: white text reads over sky and ground alike
const Rgba kLabel{170, 190, 215, 255};
const Rgba kValue{255, 255, 255, 255};
const Rgba kSlowMotion{255, 200, 60, 255};  // amber: the playback marker must catch the eye
const Rgba kWarning{255, 110, 90, 255};     // red: a flight check failed (crash, floor, volume, saturation)

std::string fixed2(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %s", value, unit);
  return text;
}

// A run's row value: altitude and speed, each with its unit.
std::string run_value(const PoseSample& s) { return fixed2(s.position_m.z(), "m") + "  " + fixed2(s.velocity_m_s.norm(), "m/s"); }

constexpr const char* kHudFontFamily = "DejaVu Sans";
constexpr const char* kPlaybackLabel = "playback";  // fonts-dejavu-core; the title in its bold face

// Coverage 0..255 of pixel (x, y) by a quarter disc of `radius` centred at (cx, cy): anti-aliased corners.
unsigned corner_coverage(int x, int y, double cx, double cy, int radius) {
  const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
  return static_cast<unsigned>(std::lround(255.0 * std::clamp(radius - d + 0.5, 0.0, 1.0)));
}

// Rounded rectangle blended over the frame: straight spans in bulk, only corner pixels one by one.
void fill_rounded_rect(Image& image, const PixelRect& r, int radius, Rgba color) {
  radius = std::min({radius, r.width / 2, r.height / 2});
  for (int y = r.y; y < r.y + r.height; ++y) {
    const bool top = y < r.y + radius, bottom = y >= r.y + r.height - radius;
    if (!top && !bottom) {
      blend_span(image.pixel(r.x, y), r.width, color);
      continue;
    }
    const double cy = top ? r.y + radius : r.y + r.height - radius;
    const double left_cx = r.x + radius, right_cx = r.x + r.width - radius;
    for (int x = r.x; x < r.x + radius; ++x) {
      if (const unsigned c = corner_coverage(x, y, left_cx, cy, radius)) blend_pixel(image.pixel(x, y), color, c);
    }
    blend_span(image.pixel(r.x + radius, y), r.width - 2 * radius, color);
    for (int x = r.x + r.width - radius; x < r.x + r.width; ++x) {
      if (const unsigned c = corner_coverage(x, y, right_cx, cy, radius)) blend_pixel(image.pixel(x, y), color, c);
    }
  }
}

std::string ellipsize(const TextRenderer& font, const std::string& line, int max_width_px) {
  if (font.advance_px(line) <= max_width_px) return line;
  std::u32string text = utf8_to_u32(line);
  while (!text.empty() && font.advance_px(u32_to_utf8(text) + "\u2026") > max_width_px) text.pop_back();
  return text.empty() ? std::string() : u32_to_utf8(text) + "\u2026";
}

// A title's words, each as the pieces a line may break after: after "_" or "-" inside a word
// ("aerial_manipulator_" "compensated"), since a file-name title has no spaces. A number keeps the word
// after it ("6 m/s" is one word: the value never leaves its unit).
std::vector<std::vector<std::string>> title_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) {
    const bool after_number = !words.empty() && std::isdigit(static_cast<unsigned char>(words.back().back()));
    if (after_number) words.back() += " " + w;
    else words.push_back(w);
  }
  std::vector<std::vector<std::string>> out;
  for (const std::string& w : words) {
    std::vector<std::string> pieces(1);
    for (size_t i = 0; i < w.size(); ++i) {
      pieces.back() += w[i];
      if ((w[i] == '_' || w[i] == '-') && i + 1 < w.size()) pieces.emplace_back();
    }
    out.push_back(pieces);
  }
  return out;
}

// Greedy wrap into lines no wider than max_width_px: at spaces, and inside a word (after its pieces) only
// when it is wider than a line of its own; a piece wider than that alone gets a line of its own (fits_in
// then says the size does not fit).
std::vector<std::string> wrap_words(const TextRenderer& font, const std::string& text, int max_width_px) {
  std::vector<std::string> lines;
  const auto fits = [&](const std::string& line) { return font.advance_px(line) <= max_width_px; };
  for (const std::vector<std::string>& pieces : title_words(text)) {
    std::string word;
    for (const std::string& p : pieces) word += p;
    if (!lines.empty() && fits(lines.back() + " " + word)) {
      lines.back() += " " + word;
      continue;
    }
    if (fits(word) || pieces.size() == 1) {
      lines.push_back(word);
      continue;
    }
    for (size_t i = 0; i < pieces.size(); ++i) {
      const std::string joined = lines.empty() ? "" : lines.back() + (i == 0 ? " " : "") + pieces[i];
      if (!lines.empty() && fits(joined)) lines.back() = joined;
      else lines.push_back(pieces[i]);
    }
  }
  return lines;
}

bool fits_in(const TextRenderer& font, const std::vector<std::string>& lines, size_t max_lines, int max_width_px) {
  if (lines.size() > max_lines) return false;
  return std::all_of(lines.begin(), lines.end(), [&](const std::string& l) { return font.advance_px(l) <= max_width_px; });
}

}  // namespace

// The title in at most kMaxTitleLines lines of at most max_width_px: wrapped at spaces in the bold title
// size, else in smaller sizes down to the value text's, and only then cut with an ellipsis.
HudTitle fit_hud_title(const std::string& title, int value_font_px, int max_width_px) {
  constexpr size_t kMaxTitleLines = 3;  // the box grows down, not across the view
  HudTitle fitted;
  if (title.empty()) return fitted;
  const int largest_px = static_cast<int>(std::lround(1.15 * value_font_px));
  for (int px = largest_px; px >= value_font_px; --px) {
    fitted.font = std::make_shared<TextRenderer>(font_file(kHudFontFamily, true), px);
    fitted.lines = wrap_words(*fitted.font, title, max_width_px);
    if (fits_in(*fitted.font, fitted.lines, kMaxTitleLines, max_width_px)) return fitted;
  }
  // Still too long at the smallest size: the first lines as they wrap, the rest cut after the last one.
  std::string rest;
  for (size_t i = kMaxTitleLines - 1; i < fitted.lines.size(); ++i) rest += (rest.empty() ? "" : " ") + fitted.lines[i];
  fitted.lines.resize(std::min(fitted.lines.size(), kMaxTitleLines - 1));
  fitted.lines.push_back(rest);
  for (std::string& line : fitted.lines) line = ellipsize(*fitted.font, line, max_width_px);
  return fitted;
}

namespace {

}  // namespace

int hud_font_px(int frame_height_px) { return std::max(10, static_cast<int>(std::lround(0.04 * frame_height_px))); }

int hud_font_px(int frame_width_px, int frame_height_px) {
  // A view narrowed by panels gets smaller text, so the box keeps to about a third of its width.
  return std::min(hud_font_px(frame_height_px), std::max(10, static_cast<int>(std::lround(0.026 * frame_width_px))));
}

struct HudOverlay::Layout {
  int frame_w = 0, frame_h = 0;
  bool fits = false;
  std::unique_ptr<TextRenderer> text;
  PixelRect rect;
  int radius = 0;
  HudTitle title;
  int title_x = 0;
  std::vector<int> title_baselines;
  int label_x = 0, value_right = 0;
  std::vector<int> row_baseline;  // time, altitude, speed; or time, then one per run
  int marker_baseline = 0;  // the playback row, when the render has speed segments
  int warning_baseline = 0;  // the warning row, when the run has flight-check findings
};

namespace {

// The latest finding at or before t_s, or none.
const HudWarning* warning_at(const std::vector<HudWarning>& warnings, double t_s) {
  const HudWarning* found = nullptr;
  for (const HudWarning& w : warnings) {
    if (w.t_s <= t_s && (!found || w.t_s >= found->t_s)) found = &w;
  }
  return found;
}

}  // namespace

std::string playback_marker(const std::vector<SpeedSegment>& segments, double t_s) {
  const SpeedSegment* g = speed_segment_at(segments, t_s);
  if (!g) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%g\u00d7", g->speed);  // "0.5×"
  return text;
}

HudOverlay::HudOverlay(const TrajectorySampler& trajectory, std::string title, const FrameOverlay* view,
                       std::vector<SpeedSegment> speed_segments, std::vector<HudRun> runs,
                       std::vector<HudWarning> warnings)
    : trajectory_(trajectory), title_(std::move(title)), view_(view), speed_segments_(std::move(speed_segments)),
      runs_(std::move(runs)), warnings_(std::move(warnings)) {
  // Widest values the flight reaches (DejaVu digits all have one width, so digits count, not values).
  double z_lo = 0.0, z_hi = 0.0, speed = 0.0;
  for (const auto& p : trajectory.path_m()) {
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
  }
  const double span_s = trajectory.end_s() - trajectory.start_s();
  for (int i = 0; i <= 2000; ++i) speed = std::max(speed, trajectory.at(trajectory.start_s() + span_s * i / 2000.0).velocity_m_s.norm());
  auto longer = [](const std::string& a, const std::string& b) { return a.size() >= b.size() ? a : b; };
  widest_time_ = longer(fixed2(trajectory.start_s(), "s"), fixed2(trajectory.end_s(), "s"));
  widest_altitude_ = longer(fixed2(z_lo, "m"), fixed2(z_hi, "m"));
  widest_speed_ = fixed2(speed, "m/s");
  for (const SpeedSegment& g : speed_segments_) widest_marker_ = longer(widest_marker_, playback_marker({g}, g.from_s));
  for (const HudWarning& w : warnings_) widest_marker_ = longer(widest_marker_, w.value);
  for (const HudRun& r : runs_) {  // the same digits rule: the largest magnitudes each run reaches
    double lo = 0.0, hi = 0.0, fastest = 0.0;
    for (const auto& p : r.trajectory->path_m()) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
    const double span = r.trajectory->end_s() - r.trajectory->start_s();
    for (int i = 0; i <= 2000; ++i) {
      fastest = std::max(fastest, r.trajectory->at(r.trajectory->start_s() + span * i / 2000.0).velocity_m_s.norm());
    }
    PoseSample widest;
    widest.position_m.z() = std::abs(lo) >= std::abs(hi) ? lo : hi;
    widest.velocity_m_s.x() = fastest;
    widest_run_value_ = longer(widest_run_value_, run_value(widest));
  }
}

std::shared_ptr<const HudOverlay::Layout> HudOverlay::layout(int frame_w, int frame_h) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (layout_ && layout_->frame_w == frame_w && layout_->frame_h == frame_h) return layout_;
  auto l = std::make_shared<Layout>();
  l->frame_w = frame_w;
  l->frame_h = frame_h;
  // Sized and placed in the 3D view (beside panels it is narrower than the frame).
  const PixelRect view = view_ ? view_->view_rect(frame_w, frame_h) : PixelRect{0, 0, frame_w, frame_h};
  const int fs = hud_font_px(view.width, view.height);
  l->text = std::make_unique<TextRenderer>(font_file(kHudFontFamily, false), fs);
  const TextRenderer& t = *l->text;
  const int margin = std::max(4, static_cast<int>(std::lround(0.025 * view.height)));
  const int pad = std::max(3, fs / 2);
  l->radius = pad;
  int label_w = std::max({t.advance_px("time"), t.advance_px("altitude"), t.advance_px("speed"),
                          t.advance_px(kPlaybackLabel)});
  for (const HudRun& r : runs_) label_w = std::max(label_w, t.advance_px(r.label));
  for (const HudWarning& w : warnings_) label_w = std::max(label_w, t.advance_px(w.label));
  // One spare digit: a frame between sampled instants may reach one more.
  const int value_w = std::max({t.advance_px(widest_time_), t.advance_px(widest_altitude_), t.advance_px(widest_speed_),
                                t.advance_px(widest_marker_), t.advance_px(widest_run_value_)}) +
                      t.advance_px("0");
  const int body_w = label_w + fs + value_w;
  // The box is as wide as its content: the values, or the title wrapped to at most kTitleShare of the frame.
  constexpr double kTitleShare = 0.34;
  const int title_max_w = std::max(body_w, static_cast<int>(kTitleShare * view.width) - 2 * pad);
  l->title = fit_hud_title(title_, fs, title_max_w);
  int content_w = body_w;
  for (const std::string& line : l->title.lines) content_w = std::max(content_w, l->title.font->advance_px(line));

  const int left = view.x + margin, top = view.y + margin;
  l->rect = PixelRect{left, top, content_w + 2 * pad, 0};
  int y = top + pad;
  l->title_x = left + pad;
  for (size_t i = 0; i < l->title.lines.size(); ++i) {
    l->title_baselines.push_back(y + l->title.font->ascender_px());
    y += l->title.font->line_height_px();
  }
  if (!l->title.lines.empty()) y += fs / 6;
  for (size_t row = 0; row < (runs_.empty() ? 3 : 1 + runs_.size()); ++row) {
    l->row_baseline.push_back(y + t.ascender_px());
    y += t.line_height_px();
  }
  if (!speed_segments_.empty()) {  // reserved for the whole video, so the box keeps its size
    l->marker_baseline = y + t.ascender_px();
    y += t.line_height_px();
  }
  if (!warnings_.empty()) {  // reserved too: the box does not grow when the crash happens
    l->warning_baseline = y + t.ascender_px();
    y += t.line_height_px();
  }
  l->rect.height = y - top + pad / 2;
  l->label_x = left + pad;
  l->value_right = left + l->rect.width - pad;
  l->fits = l->rect.x + l->rect.width <= view.x + view.width && l->rect.y + l->rect.height <= view.y + view.height;
  layout_ = l;  // the previous layout stays alive for any draw still holding it
  return l;
}

PixelRect HudOverlay::panel_rect(int frame_w, int frame_h) const {
  const auto l = layout(frame_w, frame_h);
  return l->fits ? l->rect : PixelRect{};
}

std::vector<std::string> HudOverlay::title_lines(int frame_w, int frame_h) const {
  return layout(frame_w, frame_h)->title.lines;
}

void HudOverlay::draw(double t_s, Image& frame) const {
  const std::shared_ptr<const Layout> keep = layout(frame.width, frame.height);
  const Layout& l = *keep;
  if (!l.fits) return;  // a frame too small for any readable HUD
  fill_rounded_rect(frame, l.rect, l.radius, kPanel);
  for (size_t i = 0; i < l.title.lines.size(); ++i) {
    l.title.font->draw(frame, l.title_x, l.title_baselines[i], l.title.lines[i], kValue);
  }
  std::vector<std::string> labels = {"time"}, values = {fixed2(t_s, "s")};
  std::vector<Rgba> label_colors = {kLabel};
  if (runs_.empty()) {
    const PoseSample s = trajectory_.at(t_s);
    labels.insert(labels.end(), {"altitude", "speed"});
    values.insert(values.end(), {fixed2(s.position_m.z(), "m"), fixed2(s.velocity_m_s.norm(), "m/s")});
    label_colors.insert(label_colors.end(), {kLabel, kLabel});
  }
  for (const HudRun& r : runs_) {
    labels.push_back(r.label);
    values.push_back(run_value(r.trajectory->at(t_s)));
    label_colors.push_back(r.color);
  }
  for (size_t i = 0; i < labels.size() && i < l.row_baseline.size(); ++i) {
    l.text->draw(frame, l.label_x, l.row_baseline[i], labels[i], label_colors[i]);
    l.text->draw(frame, l.value_right - l.text->advance_px(values[i]), l.row_baseline[i], values[i], kValue);
  }
  const std::string marker = playback_marker(speed_segments_, t_s);
  if (!marker.empty()) {
    l.text->draw(frame, l.label_x, l.marker_baseline, kPlaybackLabel, kSlowMotion);
    l.text->draw(frame, l.value_right - l.text->advance_px(marker), l.marker_baseline, marker, kSlowMotion);
  }
  if (const HudWarning* w = warning_at(warnings_, t_s)) {
    l.text->draw(frame, l.label_x, l.warning_baseline, w->label, kWarning);
    l.text->draw(frame, l.value_right - l.text->advance_px(w->value), l.warning_baseline, w->value, kWarning);
  }
}

namespace {

class NoOverlay : public FrameOverlay {
 public:
  void draw(double, Image&) const override {}
};

}  // namespace

std::unique_ptr<FrameOverlay> make_hud_overlay(const RenderSettings& settings, const TrajectorySampler& trajectory,
                                               const std::string& title, const FrameOverlay* view,
                                               std::vector<HudRun> runs, std::vector<HudWarning> warnings) {
  if (!settings.hud) return std::make_unique<NoOverlay>();
  return std::make_unique<HudOverlay>(trajectory, title, view, settings.speed_segments, std::move(runs),
                                      std::move(warnings));
}

}  // namespace rotorlab
