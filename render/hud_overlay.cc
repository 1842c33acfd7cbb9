#include "render/hud_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/data_paths.h"

namespace rotorlab {
namespace {

const Rgba kPanel{10, 14, 22, 150};      // dark, ~60% opaque: white text reads over sky and ground alike
const Rgba kLabel{170, 190, 215, 255};
const Rgba kValue{255, 255, 255, 255};

std::string fixed2(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %s", value, unit);
  return text;
}

constexpr const char* kHudFontFamily = "DejaVu Sans";  // fonts-dejavu-core; the title in its bold face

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

std::string fit_title(const TextRenderer& font, const std::string& title, int max_width_px) {
  if (font.advance_px(title) <= max_width_px) return title;
  std::u32string text = utf8_to_u32(title);
  while (!text.empty() && font.advance_px(u32_to_utf8(text) + "\u2026") > max_width_px) text.pop_back();
  return text.empty() ? std::string() : u32_to_utf8(text) + "\u2026";
}

}  // namespace

int hud_font_px(int frame_height_px) { return std::max(10, static_cast<int>(std::lround(0.04 * frame_height_px))); }

struct HudOverlay::Layout {
  int frame_w = 0, frame_h = 0;
  bool fits = false;
  std::unique_ptr<TextRenderer> text, title_font;
  PixelRect rect;
  int radius = 0;
  std::string title;
  int title_x = 0, title_baseline = 0;
  int label_x = 0, value_right = 0;
  int row_baseline[3] = {0, 0, 0};
};

HudOverlay::HudOverlay(const TrajectorySampler& trajectory, std::string title)
    : trajectory_(trajectory), title_(std::move(title)) {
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
}

std::shared_ptr<const HudOverlay::Layout> HudOverlay::layout(int frame_w, int frame_h) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (layout_ && layout_->frame_w == frame_w && layout_->frame_h == frame_h) return layout_;
  auto l = std::make_shared<Layout>();
  l->frame_w = frame_w;
  l->frame_h = frame_h;
  const int fs = hud_font_px(frame_h);
  l->text = std::make_unique<TextRenderer>(font_file(kHudFontFamily, false), fs);
  l->title_font = std::make_unique<TextRenderer>(font_file(kHudFontFamily, true), static_cast<int>(std::lround(1.15 * fs)));
  const TextRenderer& t = *l->text;
  const int margin = std::max(4, static_cast<int>(std::lround(0.025 * frame_h)));
  const int pad = std::max(3, fs / 2);
  l->radius = pad;
  const int label_w = std::max({t.advance_px("time"), t.advance_px("altitude"), t.advance_px("speed")});
  // One spare digit: a frame between sampled instants may reach one more.
  const int value_w = std::max({t.advance_px(widest_time_), t.advance_px(widest_altitude_), t.advance_px(widest_speed_)}) +
                      t.advance_px("0");
  const int body_w = label_w + fs + value_w;
  const int title_max_w = std::max(body_w, static_cast<int>(0.45 * frame_w) - 2 * pad);
  l->title = title_.empty() ? std::string() : fit_title(*l->title_font, title_, title_max_w);
  const int content_w = std::max(body_w, l->title.empty() ? 0 : l->title_font->advance_px(l->title));

  l->rect = PixelRect{margin, margin, content_w + 2 * pad, 0};
  int y = margin + pad;
  l->title_x = margin + pad;
  if (!l->title.empty()) {
    l->title_baseline = y + l->title_font->ascender_px();
    y += l->title_font->line_height_px() + fs / 6;
  }
  for (int& baseline : l->row_baseline) {
    baseline = y + t.ascender_px();
    y += t.line_height_px();
  }
  l->rect.height = y - margin + pad / 2;
  l->label_x = margin + pad;
  l->value_right = margin + l->rect.width - pad;
  l->fits = l->rect.x + l->rect.width <= frame_w && l->rect.y + l->rect.height <= frame_h;
  layout_ = l;  // the previous layout stays alive for any draw still holding it
  return l;
}

PixelRect HudOverlay::panel_rect(int frame_w, int frame_h) const {
  const auto l = layout(frame_w, frame_h);
  return l->fits ? l->rect : PixelRect{};
}

void HudOverlay::draw(double t_s, Image& frame) const {
  const std::shared_ptr<const Layout> keep = layout(frame.width, frame.height);
  const Layout& l = *keep;
  if (!l.fits) return;  // a frame too small for any readable HUD
  fill_rounded_rect(frame, l.rect, l.radius, kPanel);
  if (!l.title.empty()) l.title_font->draw(frame, l.title_x, l.title_baseline, l.title, kValue);
  const PoseSample s = trajectory_.at(t_s);
  const std::string labels[3] = {"time", "altitude", "speed"};
  const std::string values[3] = {fixed2(t_s, "s"), fixed2(s.position_m.z(), "m"), fixed2(s.velocity_m_s.norm(), "m/s")};
  for (int i = 0; i < 3; ++i) {
    l.text->draw(frame, l.label_x, l.row_baseline[i], labels[i], kLabel);
    l.text->draw(frame, l.value_right - l.text->advance_px(values[i]), l.row_baseline[i], values[i], kValue);
  }
}

namespace {

class NoOverlay : public FrameOverlay {
 public:
  void draw(double, Image&) const override {}
};

}  // namespace

std::unique_ptr<FrameOverlay> make_hud_overlay(const RenderSettings& settings, const TrajectorySampler& trajectory,
                                               const std::string& title) {
  if (!settings.hud) return std::make_unique<NoOverlay>();
  return std::make_unique<HudOverlay>(trajectory, title);
}

}  // namespace rotorlab
