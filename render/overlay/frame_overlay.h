#pragma once
// FrameOverlay: something drawn into each finished frame after the 3D view, in sync with time t_s:
// the HUD text (render/), the scope panels (plot/). An overlay may shrink the 3D view to make room.
#include "render/image/image.h"

namespace rotorlab {

class FrameOverlay {
 public:
  virtual ~FrameOverlay() = default;
  // Where the 3D view goes inside a frame of frame_w x frame_h (default: the whole frame).
  virtual PixelRect view_rect(int frame_w, int frame_h) const { return {0, 0, frame_w, frame_h}; }
  // Draws into the frame (the 3D view is already in view_rect). Called from the render thread.
  virtual void draw(double t_s, Image& frame) const = 0;
};

}  // namespace rotorlab
