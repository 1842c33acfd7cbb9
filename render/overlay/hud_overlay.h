#pragma once
// The HUD: title, time (s), altitude (m) and speed (m/s) (with several runs in one view: the time, then a
// row per run with its altitude and speed), and in a render with speed segments a "playback
// 0.5×" row shown (amber) only while a segment applies, on a translucent rounded panel in the top-left
// corner of each frame, drawn with FreeType (DejaVu Sans from fonts-dejavu-core).
// Sizes follow the 3D view's height (text ~4% of it, at least 10 px; less in a view narrowed by panels):
// readable from the back of a lecture hall at 720p and 1080p, still legible at 320x180. The panel keeps one width for the whole video
// (sized for the widest value the flight reaches), so it never jitters.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "render/overlay/frame_overlay.h"
#include "render/overlay/text_renderer.h"
#include "render/settings/render_settings.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {

// Value text size in pixels for a frame `frame_height_px` tall.
int hud_font_px(int frame_height_px);
// The same, no larger than a view `frame_width_px` wide allows (the 3D view beside panels is narrow).
int hud_font_px(int frame_width_px, int frame_height_px);

// The HUD title as drawn: its lines and their (bold) font.
struct HudTitle {
  std::vector<std::string> lines;
  std::shared_ptr<const TextRenderer> font;
};
// Wraps `title` at spaces into at most three lines of at most max_width_px, shrinking the font from 1.15x
// the value size down to the value size if needed; only a title that still does not fit is cut ("…").
HudTitle fit_hud_title(const std::string& title, int value_font_px, int max_width_px);

// "0.5×" while a segment holds t_s (from <= t < to), else "": the HUD's slow-motion marker.
std::string playback_marker(const std::vector<SpeedSegment>& segments, double t_s);

// A flight-check finding shown in the HUD from the time it happens: `label` in red on the left ("crashed"),
// `value` on the right ("10.2 m/s"). The row is reserved for the whole video, so the box keeps its size; from
// the first finding's time on it shows the latest finding reached.
struct HudWarning {
  double t_s = 0.0;
  std::string label;
  std::string value;
};

// One run of several in one view (the overlay layout): the HUD gives it a row of its own.
struct HudRun {
  std::string label;
  const TrajectorySampler* trajectory = nullptr;  // must outlive the overlay
  Rgba color;                                     // its label's colour (the run's)
};

class HudOverlay : public FrameOverlay {
 public:
  // `trajectory` must outlive the overlay. An empty title leaves the title row out. `view` (may be null: the
  // whole frame) is the overlay that places the 3D view, e.g. the scope panels; the HUD goes in its corner.
  // `speed_segments` (render.slow) add the playback row.
  // With `runs` (several runs in one view) the rows are the time, then one per run: its label in its
  // colour, its altitude and speed. `warnings` (the run's flight checks) add the warning row.
  HudOverlay(const TrajectorySampler& trajectory, std::string title, const FrameOverlay* view = nullptr,
             std::vector<SpeedSegment> speed_segments = {}, std::vector<HudRun> runs = {},
             std::vector<HudWarning> warnings = {});
  void draw(double t_s, Image& frame) const override;
  // The only pixels draw() changes in a frame of that size.
  PixelRect panel_rect(int frame_w, int frame_h) const;
  // The title lines drawn in a frame of that size.
  std::vector<std::string> title_lines(int frame_w, int frame_h) const;

 private:
  struct Layout;
  std::shared_ptr<const Layout> layout(int frame_w, int frame_h) const;  // built once per frame size

  const TrajectorySampler& trajectory_;
  std::string title_;
  const FrameOverlay* view_ = nullptr;
  std::vector<SpeedSegment> speed_segments_;
  std::vector<HudRun> runs_;
  std::vector<HudWarning> warnings_;
  std::string widest_run_value_;
  std::string widest_time_, widest_altitude_, widest_speed_, widest_marker_;  // for the fixed panel width
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const Layout> layout_;
};

// The HUD for a render: draws nothing when settings.hud is false (so callers need no special case).
std::unique_ptr<FrameOverlay> make_hud_overlay(const RenderSettings& settings, const TrajectorySampler& trajectory,
                                               const std::string& title, const FrameOverlay* view = nullptr,
                                               std::vector<HudRun> runs = {}, std::vector<HudWarning> warnings = {});

}  // namespace rotorlab
