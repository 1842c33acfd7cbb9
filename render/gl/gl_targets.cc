#include "render/gl/gl_targets.h"

#include <algorithm>
#include <stdexcept>

namespace rotorlab {

void FrameTargets::release() {
  glDeleteFramebuffers(1, &draw_fbo_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteFramebuffers(1, &post_fbo_);
  glDeleteFramebuffers(1, &background_fbo_);
  glDeleteRenderbuffers(1, &background_rb_);
  glDeleteRenderbuffers(1, &color_rb_);
  glDeleteRenderbuffers(1, &depth_rb_);
  glDeleteRenderbuffers(1, &resolve_rb_);
  glDeleteRenderbuffers(1, &post_rb_);
  glDeleteTextures(1, &scene_texture_);
  glDeleteTextures(1, &layer_texture_);
  glDeleteTextures(1, &base_texture_);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteVertexArrays(1, &rects_vao_);
  glDeleteBuffers(1, &rects_vbo_);
  draw_fbo_ = resolve_fbo_ = post_fbo_ = color_rb_ = depth_rb_ = resolve_rb_ = post_rb_ = scene_texture_ = 0;
  layer_texture_ = base_texture_ = rects_vao_ = rects_vbo_ = 0;
  empty_vao_ = background_fbo_ = background_rb_ = 0;
  background_saved_ = false;
}

namespace {

constexpr int kRectsTextureUnit = 3;  // 0: the shadow map, 1: FXAA's input

GLuint renderbuffer(GLenum format, int samples, int w, int h) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  }
  return rb;
}

// The FXAA pass's input: bilinear (its edge search and final tap sample between pixels), clamped at the border.
GLuint scene_texture(int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return t;
}

void check_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string(what) + " framebuffer incomplete (status 0x" + std::to_string(status) + ")");
  }
}

}  // namespace

void FrameTargets::ensure(int width_px, int height_px, int samples, const TargetPrograms& programs, bool layered,
                          int max_layer_pixels) {
  ShaderProgram* fxaa = programs.fxaa;
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  layered = layered && samples > 1;
  if (layered && (!programs.layer_copy || !programs.layer_resolve)) {
    throw std::logic_error("FrameTargets: a multisampled layer needs its copy and resolve programs");
  }
  const int band_rows = layered ? std::clamp(max_layer_pixels / std::max(1, width_px), 1, height_px) : height_px;
  if (width_px == width_ && height_px == height_ && samples == samples_ && fxaa == programs_.fxaa && layered == layered_ &&
      band_rows == band_rows_) {
    return;
  }
  release();
  width_ = width_px;
  height_ = height_px;
  samples_ = samples;
  programs_ = programs;
  layered_ = layered;
  band_rows_ = band_rows;
  if (fxaa) scene_texture_ = scene_texture(width_px, height_px);
  glGenFramebuffers(1, &draw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  if (fxaa && samples == 1) {  // drawn straight into the filter's input
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_texture_, 0);
  } else if (layered) {  // read by the resolve's shader
    glGenTextures(1, &layer_texture_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, layer_texture_);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width_px, band_rows, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, layer_texture_, 0);
  } else {
    color_rb_ = renderbuffer(GL_RGBA8, samples, width_px, band_rows);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  }
  depth_rb_ = renderbuffer(GL_DEPTH_COMPONENT24, samples, width_px, band_rows);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  check_complete("scene");
  if (samples > 1) {
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    if (fxaa) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_texture_, 0);
    } else if (layered) {  // read by the copy's shader
      base_texture_ = scene_texture(width_px, height_px);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, base_texture_, 0);
    } else {
      resolve_rb_ = renderbuffer(GL_RGBA8, 1, width_px, height_px);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    }
    check_complete("resolve");
  }
  if (layered) {
    glGenVertexArrays(1, &rects_vao_);
    glGenBuffers(1, &rects_vbo_);
    glBindVertexArray(rects_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, rects_vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
  }
  if (fxaa) {
    glGenFramebuffers(1, &post_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, post_fbo_);
    post_rb_ = renderbuffer(GL_RGBA8, 1, width_px, height_px);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, post_rb_);
    check_complete("post-process");
    glGenVertexArrays(1, &empty_vao_);  // the full-screen triangle comes from gl_VertexID; core GL needs a VAO
  }
}

void FrameTargets::run_fxaa() const {
  glBindFramebuffer(GL_FRAMEBUFFER, post_fbo_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glActiveTexture(GL_TEXTURE1);  // unit 0 is the shadow map's
  glBindTexture(GL_TEXTURE_2D, scene_texture_);
  programs_.fxaa->use();
  programs_.fxaa->set("u_scene", 1);
  programs_.fxaa->set("u_rcp_frame", Eigen::Vector2f(1.0f / float(width_), 1.0f / float(height_)));
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_DEPTH_TEST);
}

void FrameTargets::save_background(const std::vector<PixelRect>& rects) {
  if (!keeps_background()) return;
  const bool whole = rects.size() == 1 && clamp_rect(rects[0]).width == width_ && clamp_rect(rects[0]).height == height_;
  if (!whole && !background_saved_) throw std::logic_error("FrameTargets: a part of the background saved before all of it");
  if (!background_fbo_) {
    glGenFramebuffers(1, &background_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, background_fbo_);
    background_rb_ = renderbuffer(GL_RGBA8, 1, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, background_rb_);
    check_complete("background");
  }
  copy_rects(layered_ ? resolve_fbo_ : draw_fbo_, background_fbo_, rects);
  background_saved_ = true;
  bind_for_drawing();
}

void FrameTargets::restore_background(const std::vector<PixelRect>& rects) const {
  copy_rects(background_fbo_, layered_ ? resolve_fbo_ : draw_fbo_, rects);
  bind_for_drawing();
}

// Same size, format and sample count, no scissor: llvmpipe copies the memory (util_try_blit_via_copy_region).
void FrameTargets::copy_rects(GLuint from, GLuint to, const std::vector<PixelRect>& rects) const {
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  for (const PixelRect& r : rects) {
    const PixelRect c = clamp_rect(r);
    if (c.width == 0 || c.height == 0) continue;
    const int x1 = c.x + c.width, y1 = c.y + c.height;
    glBlitFramebuffer(c.x, c.y, x1, y1, c.x, c.y, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
}

void FrameTargets::bind_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, layered_ ? resolve_fbo_ : draw_fbo_);
  glViewport(0, 0, width_, height_);
}

PixelRect FrameTargets::clamp_rect(const PixelRect& r) const {
  const int x0 = std::clamp(r.x, 0, width_), y0 = std::clamp(r.y, 0, height_);
  const int x1 = std::clamp(r.x + r.width, x0, width_), y1 = std::clamp(r.y + r.height, y0, height_);
  return {x0, y0, x1 - x0, y1 - y0};
}

int FrameTargets::begin_layer(const std::vector<PixelRect>& rects) {
  if (!layered_) {
    layer_ = band_ = {0, 0, width_, height_};
    layer_rects_ = {layer_};
    return 1;
  }
  layer_rects_.clear();
  int x0 = width_, y0 = height_, x1 = 0, y1 = 0;
  for (const PixelRect& r : rects) {
    const PixelRect c = clamp_rect(r);
    if (c.width == 0 || c.height == 0) continue;
    layer_rects_.push_back(c);
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x + c.width);
    y1 = std::max(y1, c.y + c.height);
  }
  if (layer_rects_.empty()) return 0;
  layer_ = {x0, y0, x1 - x0, y1 - y0};
  // Bands on a fixed grid of the frame's rows (band k: rows [k R, (k + 1) R)), whatever the layer: each
  // row is always drawn with the same viewport shift, so a part of the frame drawn again (a still camera's
  // moving rectangle) gets the same pixels as the whole frame drawn at once.
  first_band_ = layer_.y / band_rows_;
  return (layer_.y + layer_.height - 1) / band_rows_ - first_band_ + 1;
}

void FrameTargets::begin_band(int index) {
  if (!layered_) return;
  const int grid_y = (first_band_ + index) * band_rows_;
  const int y0 = std::max(layer_.y, grid_y), y1 = std::min(layer_.y + layer_.height, grid_y + band_rows_);
  band_ = {layer_.x, y0, layer_.width, y1 - y0};
  // A buffer as tall as the frame is drawn unshifted (the same pixels as before the bands existed).
  band_offset_y_ = band_rows_ < height_ ? grid_y : 0;
  const int dy = band_offset_y_;
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  ShaderProgram& copy = *programs_.layer_copy;  // colour and the far depth, in one draw
  copy.use();
  copy.set("u_dy_px", dy);
  copy.set("u_base", kRectsTextureUnit);
  GLint depth_func = GL_LESS;
  GLboolean depth_test = GL_FALSE;
  glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
  glGetBooleanv(GL_DEPTH_TEST, &depth_test);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  draw_band_rects(copy, GL_TEXTURE_2D, programs_.fxaa ? scene_texture_ : base_texture_, band_rows_, dy);
  glDepthFunc(GLenum(depth_func));  // the caller's depth test, as it was
  if (!depth_test) glDisable(GL_DEPTH_TEST);
  glViewport(0, -dy, width_, height_);
  glEnable(GL_SCISSOR_TEST);  // nothing outside the band is copied back
  scissor(band_);
}

std::vector<PixelRect> FrameTargets::band_rects() const {
  std::vector<PixelRect> out;
  for (const PixelRect& r : layer_rects_) {
    const int x0 = std::max(r.x, band_.x), y0 = std::max(r.y, band_.y);
    const int x1 = std::min(r.x + r.width, band_.x + band_.width), y1 = std::min(r.y + r.height, band_.y + band_.height);
    if (x1 > x0 && y1 > y0) out.push_back({x0, y0, x1 - x0, y1 - y0});
  }
  return out;
}

bool FrameTargets::scissor(const PixelRect& rect) const {
  const int x0 = std::max(rect.x, band_.x), y0 = std::max(rect.y, band_.y);
  const int x1 = std::min(rect.x + rect.width, band_.x + band_.width);
  const int y1 = std::min(rect.y + rect.height, band_.y + band_.height);
  if (x1 <= x0 || y1 <= y0) return false;
  glScissor(x0, y0 - band_offset_y_, x1 - x0, y1 - y0);
  return true;
}

void FrameTargets::end_band() const {
  if (!layered_) return;
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  ShaderProgram& resolve = *programs_.layer_resolve;
  resolve.use();
  resolve.set("u_dy_px", band_offset_y_);
  resolve.set("u_samples", samples_);
  resolve.set("u_layer", kRectsTextureUnit);
  GLboolean depth_test = GL_FALSE;
  glGetBooleanv(GL_DEPTH_TEST, &depth_test);
  glDisable(GL_DEPTH_TEST);
  draw_band_rects(resolve, GL_TEXTURE_2D_MULTISAMPLE, layer_texture_, height_, 0);
  if (depth_test) glEnable(GL_DEPTH_TEST);
}

void FrameTargets::draw_band_rects(ShaderProgram& program, GLenum texture_kind, GLuint texture, int target_rows,
                                   int target_row0) const {
  std::vector<float> corners;  // two triangles a rectangle, in the target's pixels
  for (const PixelRect& r : band_rects()) {
    const float x0 = float(r.x), x1 = float(r.x + r.width);
    const float y0 = float(r.y - target_row0), y1 = float(r.y + r.height - target_row0);
    corners.insert(corners.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
  }
  GLint vao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  GLboolean blend = GL_FALSE, cull = GL_FALSE;
  glGetBooleanv(GL_BLEND, &blend);
  glGetBooleanv(GL_CULL_FACE, &cull);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glViewport(0, 0, width_, target_rows);
  program.set("u_target_px", Eigen::Vector2f(float(width_), float(target_rows)));
  glActiveTexture(GL_TEXTURE0 + kRectsTextureUnit);
  glBindTexture(texture_kind, texture);
  glBindVertexArray(rects_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, rects_vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(float)), corners.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(corners.size() / 2));
  glBindTexture(texture_kind, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(GLuint(vao));
  if (blend) glEnable(GL_BLEND);
  if (cull) glEnable(GL_CULL_FACE);
}

void FrameTargets::read(Image& out, int x_px, int y_px) const {
  if (x_px < 0 || y_px < 0 || x_px + width_ > out.width || y_px + height_ > out.height) {
    throw std::logic_error("FrameTargets::read: the view does not fit the image");
  }
  if (layered_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);  // end_layer() resolved into the base
  } else if (samples_ > 1) {
    // Measured on llvmpipe: the blit resolve is faster than a shader pass averaging texelFetch samples.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  }
  if (programs_.fxaa) {
    run_fxaa();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, post_fbo_);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, out.width);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.pixel(x_px, y_px));
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

ShadowMap::ShadowMap(int size_px) : size_(size_px) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_, size_, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
               nullptr);
  // Linear filtering with depth comparison: each lookup is a 2x2 PCF, the shader adds a few offset taps.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float white[4] = {1, 1, 1, 1};  // outside the map: lit
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_complete("shadow map");
}

ShadowMap::~ShadowMap() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void ShadowMap::bind_for_drawing() {
  ++version_;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, size_, size_);
}

void ShadowMap::copy_from(const ShadowMap& other) { copy_from(other, {0, 0, size_, size_}); }

void ShadowMap::copy_from(const ShadowMap& other, const PixelRect& texels) {
  ++version_;
  const int x0 = std::clamp(texels.x, 0, size_), y0 = std::clamp(texels.y, 0, size_);
  const int x1 = std::clamp(texels.x + texels.width, x0, size_), y1 = std::clamp(texels.y + texels.height, y0, size_);
  if (x1 == x0 || y1 == y0) return;
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, other.fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

void ShadowMap::bind_texture(GLenum unit) const {
  glActiveTexture(unit);
  glBindTexture(GL_TEXTURE_2D, texture_);
}

}  // namespace rotorlab
