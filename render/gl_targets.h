#pragma once
// Off-screen render targets: the multisampled colour+depth framebuffer the scene is drawn into, the
// single-sample one it is resolved to before read-back, and the shadow map (a depth texture).
#include <glad/gl.h>

#include "render/image.h"

namespace rotorlab {

class FrameTargets {
 public:
  FrameTargets() = default;
  ~FrameTargets() { release(); }
  FrameTargets(const FrameTargets&) = delete;
  FrameTargets& operator=(const FrameTargets&) = delete;

  // (Re)creates the buffers when the size or sample count changes; samples <= 1 means no MSAA.
  void ensure(int width_px, int height_px, int samples);
  void bind_for_drawing() const;
  // Resolves MSAA and reads the pixels into `out` (already width x height) in GL row order.
  void read(Image& out) const;
  int samples() const { return samples_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = -1;
  GLuint draw_fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  GLuint resolve_fbo_ = 0, resolve_rb_ = 0;
};

class ShadowMap {
 public:
  explicit ShadowMap(int size_px);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;
  void bind_for_drawing() const;  // sets the viewport too
  void bind_texture(GLenum unit) const;
  int size() const { return size_; }

 private:
  int size_;
  GLuint fbo_ = 0, texture_ = 0;
};

}  // namespace rotorlab
