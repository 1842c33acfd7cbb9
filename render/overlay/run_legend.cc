#include "render/overlay/run_legend.h"

#include <algorithm>

#include "render/overlay/font_file.h"
#include "render/overlay/hud_overlay.h"

namespace rotorlab {
namespace {

void fill(Image& image, const PixelRect& r, Rgba c) {
  for (int y = std::max(0, r.y); y < std::min(image.height, r.y + r.height); ++y) {
    for (int x = std::max(0, r.x); x < std::min(image.width, r.x + r.width); ++x) blend_pixel(image.pixel(x, y), c, c.a);
  }
}

uint8_t byte(double v) { return static_cast<uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

}  // namespace

Eigen::Vector3d run_color(size_t run) {
  static const Eigen::Vector3d kColors[] = {{0.0, 0.45, 0.70}, {0.84, 0.37, 0.0}, {0.0, 0.62, 0.45}, {0.80, 0.47, 0.65}};
  return kColors[run % 4];
}

RunLegend::RunLegend(std::vector<LegendEntry> entries, std::vector<PixelRect> panes, const FrameOverlay* view)
    : entries_(std::move(entries)), panes_(std::move(panes)), view_(view) {}

const TextRenderer& RunLegend::font(int frame_h) const {
  if (!font_ || font_frame_h_ != frame_h) {
    font_ = std::make_unique<TextRenderer>(font_file("DejaVu Sans", false), hud_font_px(frame_h));
    font_frame_h_ = frame_h;
  }
  return *font_;
}

PixelRect RunLegend::panel_rect(size_t first, size_t last, int right, int top, int frame_h) const {
  const TextRenderer& f = font(frame_h);
  const int line = f.line_height_px(), pad = std::max(3, line / 3), swatch = f.ascender_px();
  int widest = 0;
  for (size_t i = first; i < last; ++i) widest = std::max(widest, f.advance_px(entries_[i].label));
  const int width = pad + swatch + pad + widest + pad;
  const int height = pad + static_cast<int>(last - first) * line + pad;
  return {right - pad - width, top + pad, width, height};
}

void RunLegend::draw_panel(Image& frame, size_t first, size_t last, int right, int top) const {
  const TextRenderer& f = font(frame.height);
  const PixelRect panel = panel_rect(first, last, right, top, frame.height);
  fill(frame, panel, Rgba{16, 18, 22, 170});
  const int line = f.line_height_px(), pad = std::max(3, line / 3), swatch = f.ascender_px();
  for (size_t i = first; i < last; ++i) {
    const int baseline = panel.y + pad + static_cast<int>(i - first) * line + f.ascender_px();
    const Eigen::Vector3d& c = entries_[i].color_rgb;
    fill(frame, {panel.x + pad, baseline - swatch, swatch, swatch}, Rgba{byte(c.x()), byte(c.y()), byte(c.z()), 255});
    f.draw(frame, panel.x + pad + swatch + pad, baseline, entries_[i].label, Rgba{240, 240, 240, 255});
  }
}

void RunLegend::draw(double /*t_s*/, Image& frame) const {
  if (panes_.empty()) {
    const PixelRect view = view_ ? view_->view_rect(frame.width, frame.height) : PixelRect{0, 0, frame.width, frame.height};
    draw_panel(frame, 0, entries_.size(), view.x + view.width, view.y);
    return;
  }
  for (size_t i = 0; i < entries_.size() && i < panes_.size(); ++i) {
    draw_panel(frame, i, i + 1, panes_[i].x + panes_[i].width, panes_[i].y);
  }
}

}  // namespace rotorlab
