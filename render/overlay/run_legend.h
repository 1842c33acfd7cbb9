#pragma once
// The legend of a video with several runs (rotorlab render --trajectory A --trajectory B ...): one row per
// run, a swatch of its colour and its label, on a translucent panel. `overlay` layout: one panel in the
// top-right corner of the 3D view; `split` layout: each pane's own label in its top-right corner.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "render/overlay/frame_overlay.h"
#include "render/overlay/text_renderer.h"

namespace rotorlab {

struct LegendEntry {
  std::string label;
  Eigen::Vector3d color_rgb = Eigen::Vector3d::Ones();
};

// Colours for runs 1..4 (and on, cycling): distinct on the sky and the grey ground, and for the common
// colour-vision deficiencies (Okabe-Ito's blue, vermillion, bluish green, reddish purple).
Eigen::Vector3d run_color(size_t run);

class RunLegend : public FrameOverlay {
 public:
  // panes empty: one panel listing every entry in the top-right of the frame (or of view_rect of `view`,
  // when given); else entry i is drawn in pane i.
  RunLegend(std::vector<LegendEntry> entries, std::vector<PixelRect> panes, const FrameOverlay* view = nullptr);
  void draw(double t_s, Image& frame) const override;
  // The panel of entries [first, last) whose top-right corner is at (right, top), for a frame `frame_h` tall.
  PixelRect panel_rect(size_t first, size_t last, int right, int top, int frame_h) const;

 private:
  void draw_panel(Image& frame, size_t first, size_t last, int right, int top) const;
  const TextRenderer& font(int frame_h) const;

  std::vector<LegendEntry> entries_;
  std::vector<PixelRect> panes_;
  const FrameOverlay* view_ = nullptr;
  mutable std::unique_ptr<TextRenderer> font_;  // made on the render thread at the first frame's size
  mutable int font_frame_h_ = 0;
};

}  // namespace rotorlab
