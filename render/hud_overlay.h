#pragma once
// The HUD: title, time (s), altitude (m) and speed (m/s) on a translucent rounded panel in the top-left
// corner of each frame, drawn with FreeType (DejaVu Sans from fonts-dejavu-core).
// Sizes follow the frame height (text ~4% of it, at least 10 px): readable from the back of a lecture
// hall at 720p and 1080p, still legible at 320x180. The panel keeps one width for the whole video
// (sized for the widest value the flight reaches), so it never jitters.
#include <memory>
#include <mutex>
#include <string>

#include "render/frame_overlay.h"
#include "render/render_settings.h"
#include "render/text_renderer.h"
#include "render/trajectory_sampler.h"

namespace rotorlab {

// Value text size in pixels for a frame `frame_height_px` tall.
int hud_font_px(int frame_height_px);

class HudOverlay : public FrameOverlay {
 public:
  // `trajectory` must outlive the overlay. An empty title leaves the title row out.
  HudOverlay(const TrajectorySampler& trajectory, std::string title);
  void draw(double t_s, Image& frame) const override;
  // The only pixels draw() changes in a frame of that size.
  PixelRect panel_rect(int frame_w, int frame_h) const;

 private:
  struct Layout;
  std::shared_ptr<const Layout> layout(int frame_w, int frame_h) const;  // built once per frame size

  const TrajectorySampler& trajectory_;
  std::string title_;
  std::string widest_time_, widest_altitude_, widest_speed_;  // for the fixed panel width
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const Layout> layout_;
};

// The HUD for a render: draws nothing when settings.hud is false (so callers need no special case).
std::unique_ptr<FrameOverlay> make_hud_overlay(const RenderSettings& settings, const TrajectorySampler& trajectory,
                                               const std::string& title);

}  // namespace rotorlab
