#pragma once
// Off-screen render targets: the (multisampled) colour+depth framebuffer the scene is drawn into, the
// single-sample one it is resolved to, the post-process anti-aliasing pass (FXAA) into the one read back,
// and the shadow map (a depth texture).
#include <glad/gl.h>

#include <cstdint>
#include <vector>

#include "render/gl/shader.h"
#include "render/image/image.h"

namespace rotorlab {

// The device's programs the targets draw with.
struct TargetPrograms {
  ShaderProgram* fxaa = nullptr;           // filters the resolved image before read-back; nullptr: none
  ShaderProgram* layer_copy = nullptr;     // layered: the base into the multisampled buffer (kLayerCopyFragment)
  ShaderProgram* layer_resolve = nullptr;  // layered: the multisampled buffer back (kLayerResolveFragment)
};

class FrameTargets {
 public:
  FrameTargets() = default;
  ~FrameTargets() { release(); }
  FrameTargets(const FrameTargets&) = delete;
  FrameTargets& operator=(const FrameTargets&) = delete;

  // (Re)creates the buffers when the size, sample count or post filter changes; samples <= 1 means no
  // MSAA; `programs.fxaa` filters the resolved image before read-back.
  // `layered` (with samples > 1): only what is drawn between begin_band() and end_band() is multisampled, in a
  // buffer of the frame's width and at most `max_layer_pixels` / width rows (at least one): a taller layer is
  // drawn in bands of those rows, so the multisampled buffers need not cover a large frame (1080p: 66 MB).
  // It needs `programs.layer_copy` and `layer_resolve`.
  void ensure(int width_px, int height_px, int samples, const TargetPrograms& programs, bool layered = false,
              int max_layer_pixels = 1 << 30);
  // The framebuffer drawn into first: the single-sample base when layered, else the only one.
  void bind_for_drawing() const;
  // Layered: sets the disjoint rectangles that are multisampled together (GL pixel rows, bottom-up; clamped
  // to the frame): where the meshes are on screen. Each band copies and resolves only their pixels, so one
  // pass of the meshes draws them all (drawn pixels must lie inside them; the rest of their bounding
  // rectangle in the multisampled buffer is left as it was). Returns in how many bands they are drawn (0 when
  // none). Not layered: the whole frame, one band.
  int begin_layer(const std::vector<PixelRect>& rects);
  // Layered: copies band `index` of the layer from the base into the multisampled buffer (every sample) and
  // binds it with a cleared depth, the viewport placed so that frame pixel rows land on the band's rows
  // (bands lie on a fixed grid of rows: a row is drawn with the same shift whatever the layer);
  // end_band() resolves it back into the base. What is drawn in between is anti-aliased; the base (sky and
  // ground, smooth by their own shaders) was drawn once per pixel instead of once per sample.
  void begin_band(int index);
  void end_band() const;
  // Scissors drawing to `rect` (frame pixels, GL rows) within the current band; false when nothing is left.
  bool scissor(const PixelRect& rect) const;
  // Resolves MSAA, runs the post filter and reads the pixels into `out` (at least width x height) at column
  // x_px, row y_px on, in GL row order: a view straight into its place in a larger frame.
  void read(Image& out, int x_px = 0, int y_px = 0) const;
  // The background (the static part of the picture: FrameRenderer), kept between frames: a view whose
  // camera has not moved gets it back by a copy (llvmpipe: a memcpy) instead of drawing it again. Only
  // where the base is single-sample (layered MSAA, no MSAA, FXAA); save_background() is a no-op otherwise.
  // Both copy only `rects` (frame pixels, GL rows): a still camera's frame differs from the kept one only
  // where the moving meshes were drawn and where the static part changed. The first save must
  // be the whole frame.
  bool keeps_background() const { return layered_ || samples_ == 1; }
  void save_background(const std::vector<PixelRect>& rects);
  bool has_background() const { return background_saved_; }
  void restore_background(const std::vector<PixelRect>& rects) const;  // into the base; binds it for drawing
  int samples() const { return samples_; }
  bool layered() const { return layered_; }

 private:
  void release();
  void run_fxaa() const;
  void copy_rects(GLuint from, GLuint to, const std::vector<PixelRect>& rects) const;
  // Layered: draws the band's rectangles into the bound framebuffer (`target_rows` tall, whose row 0 is frame
  // row `target_row0`) with `program`, reading `texture` (of `texture_kind`) on a unit of its own.
  void draw_band_rects(ShaderProgram& program, GLenum texture_kind, GLuint texture, int target_rows,
                       int target_row0) const;
  PixelRect clamp_rect(const PixelRect& r) const;
  PixelRect layer_, band_;   // the layer (its rectangles' bounds); the band being drawn (frame pixels)
  std::vector<PixelRect> layer_rects_;  // the layer's rectangles (clamped), copied and resolved
  std::vector<PixelRect> band_rects() const;  // the layer's rectangles within the band being drawn
  int band_offset_y_ = 0;    // frame row of the multisampled buffer's row 0 (0 when it spans the frame)
  int first_band_ = 0;       // the layer's first band on the grid of band_rows_ rows
  int width_ = 0, height_ = 0, samples_ = -1, band_rows_ = 0;
  bool layered_ = false;
  TargetPrograms programs_;
  GLuint draw_fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;  // layered: the multisampled layer (colour: layer_texture_)
  GLuint resolve_fbo_ = 0, resolve_rb_ = 0;           // layered: the single-sample base (colour: base_texture_)
  GLuint layer_texture_ = 0, base_texture_ = 0;       // layered: sampled by each other's copy
  GLuint rects_vao_ = 0, rects_vbo_ = 0;              // layered: the quads of the band's rectangles
  GLuint scene_texture_ = 0;  // with FXAA: the single-sample scene (drawn into or resolved to), its input
  GLuint post_fbo_ = 0, post_rb_ = 0, empty_vao_ = 0;  // with FXAA: its output, read back
  GLuint background_fbo_ = 0, background_rb_ = 0;      // the saved background (same size, single-sample)
  bool background_saved_ = false;
};

class ShadowMap {
 public:
  explicit ShadowMap(int size_px);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;
  void bind_for_drawing();  // sets the viewport too
  void bind_texture(GLenum unit) const;
  // Copies `other`'s depth (the same size) into this map (llvmpipe: a memcpy), all of it or the texels
  // inside `texels`.
  void copy_from(const ShadowMap& other);
  void copy_from(const ShadowMap& other, const PixelRect& texels);
  int size() const { return size_; }
  // Counts the writes (bind_for_drawing, copy_from): a view that shares the device's map knows from it
  // whether the map still holds what it left there.
  int64_t version() const { return version_; }

 private:
  int size_;
  int64_t version_ = 0;
  GLuint fbo_ = 0, texture_ = 0;
};

}  // namespace rotorlab
