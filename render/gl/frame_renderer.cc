#include "render/gl/frame_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <optional>

#include "render/gl/fog_reach.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_targets.h"
#include "render/gl/mesh_buffer.h"
#include "render/gl/shader.h"
#include "render/view/draw_scene.h"

namespace rotorlab {
namespace {

// Sun from the default camera's side and 60 degrees up: faces are lit, shadows fall behind the airframe.
const Eigen::Vector3f kTowardsSun = Eigen::Vector3f(-0.53f, -0.23f, 1.0f).normalized();
const Eigen::Vector3f kHorizon{0.86f, 0.90f, 0.95f};
const Eigen::Vector3f kZenith{0.34f, 0.54f, 0.84f};
const Eigen::Vector3f kBelowGround{0.62f, 0.62f, 0.60f};  // the ground seen edge-on (orthographic side view)
constexpr double kMaxShadowRadius_m = 15.0;  // beyond this the map follows the airframe
constexpr double kFar_m = 3000.0;

// The sun's view (gluLookAt), through the camera's own view matrix.
Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  CameraPose pose;
  pose.eye_m = eye.cast<double>();
  pose.target_m = target.cast<double>();
  pose.up = up.cast<double>();
  return view_matrix(pose);
}

// Orthographic projection of the view-space box [left, right] x [bottom, top] x [-far, -near].
Eigen::Matrix4f ortho(float left, float right, float bottom, float top, float near_m, float far_m) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / (right - left);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 1) = 2.0f / (top - bottom);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 2) = -2.0f / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

// Image rows (GL order, [first, last)) in which the view looks above the horizon; empty when none does.
// The sky is drawn only there: everything below is covered by the ground (and fog matches the horizon).
std::pair<int, int> sky_rows(const Eigen::Matrix4f& inverse_view_proj, int height_px) {
  constexpr int kSteps = 48;
  int lo = height_px, hi = 0;
  for (int j = 0; j <= kSteps; ++j) {
    const float y = -1.0f + 2.0f * float(j) / kSteps;
    for (float x : {-1.0f, 0.0f, 1.0f}) {
      const Eigen::Vector4f a = inverse_view_proj * Eigen::Vector4f(x, y, -1.0f, 1.0f);
      const Eigen::Vector4f b = inverse_view_proj * Eigen::Vector4f(x, y, 1.0f, 1.0f);
      const Eigen::Vector3f dir = (b.head<3>() / b.w() - a.head<3>() / a.w()).normalized();
      if (dir.z() > -0.02f) {
        const int row = int((y + 1.0f) * 0.5f * float(height_px));
        lo = std::min(lo, row - height_px / kSteps - 1);
        hi = std::max(hi, row + height_px / kSteps + 1);
      }
    }
  }
  return {std::max(0, lo), std::min(height_px, hi)};
}

// Corners of batches [begin, end)'s instance bounds, in the world.
std::vector<Eigen::Vector3f> bound_corners(const std::vector<Batch>& batches, size_t begin, size_t end,
                                           const MeshBuffer& meshes) {
  std::vector<Eigen::Vector3f> corners;
  for (size_t b = begin; b < end; ++b) {
    const Eigen::AlignedBox3f& box = meshes.bounds(batches[b].mesh);
    for (const Instance& i : batches[b].instances) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3f p = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c));
        corners.push_back((i.model * p.homogeneous()).head<3>());
      }
    }
  }
  return corners;
}

std::vector<Eigen::Vector3f> box_corners(const Eigen::AlignedBox3f& box) {
  std::vector<Eigen::Vector3f> corners;
  for (int c = 0; c < 8; ++c) corners.push_back(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
  return corners;
}

// Light clip-space xy box around shadow casters (corners in the world), so the shaders look the shadow map
// up only where a shadow can fall.
Eigen::Vector4f light_box(const std::vector<Eigen::Vector3f>& corners, const Eigen::Matrix4f& light) {
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(2.0f), hi = Eigen::Vector2f::Constant(-2.0f);
  for (const Eigen::Vector3f& q : corners) {
    const Eigen::Vector2f p = (light * q.homogeneous()).head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2f margin = Eigen::Vector2f::Constant(0.01f);
  return Eigen::Vector4f(lo.x() - margin.x(), lo.y() - margin.y(), hi.x() + margin.x(), hi.y() + margin.y());
}

// Shadow-map texels under a light clip-space box (light_box: already a margin around its casters), a texel
// more on each side for rasterisation's rounding; empty for an empty box.
PixelRect texel_rect(const Eigen::Vector4f& box, int size_px) {
  if (box.x() > box.z() || box.y() > box.w()) return {0, 0, 0, 0};
  const auto texel = [size_px](float ndc, float round_by) {
    return static_cast<int>(std::clamp(std::floor((ndc * 0.5f + 0.5f) * float(size_px) + round_by), 0.0f, float(size_px)));
  };
  const int x0 = texel(box.x(), -1.0f), x1 = texel(box.z(), 2.0f), y0 = texel(box.y(), -1.0f), y1 = texel(box.w(), 2.0f);
  return {x0, y0, x1 - x0, y1 - y0};
}

// Pixels (GL rows) of the NDC box [lo, hi], a pixel of margin around (two on the far side: multisampled edges).
PixelRect pixel_rect(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, int width_px, int height_px) {
  const auto pixel = [](float ndc, int size, float round_by) {
    return static_cast<int>(std::clamp(std::floor((ndc * 0.5f + 0.5f) * float(size) + round_by), -1.0f, float(size) + 1.0f));
  };
  const int x0 = pixel(lo.x(), width_px, -1.0f), x1 = pixel(hi.x(), width_px, 2.0f);
  const int y0 = pixel(lo.y(), height_px, -1.0f), y1 = pixel(hi.y(), height_px, 2.0f);
  return {x0, y0, x1 - x0, y1 - y0};
}

// Pixels (GL rows) that the projections of `points` span, a pixel of margin around (two on the far side:
// multisampled edges). The whole frame when a point lies behind the camera (a projection is unbounded
// there); empty for no points.
PixelRect screen_rect(const std::vector<Eigen::Vector3f>& points, const Eigen::Matrix4f& view_proj, int width_px,
                      int height_px) {
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(1e30f), hi = Eigen::Vector2f::Constant(-1e30f);
  for (const Eigen::Vector3f& q : points) {
    const Eigen::Vector4f p = view_proj * q.homogeneous();
    if (p.w() < 1e-4f) return {0, 0, width_px, height_px};
    lo = lo.cwiseMin(p.head<2>() / p.w());
    hi = hi.cwiseMax(p.head<2>() / p.w());
  }
  if (points.empty()) return {0, 0, 0, 0};
  return pixel_rect(lo, hi, width_px, height_px);
}

// Pixels (GL rows) that a box (its 8 corners in the world, in Eigen's corner order: bit 0 x, bit 1 y, bit 2 z)
// covers on screen, as screen_rect() but only its part in front of the camera: the edges crossing the near
// side are cut there, so a box reaching behind the camera (a path tube passing it) bounds what it shows
// instead of the whole frame. Empty when all of it is behind.
PixelRect box_screen_rect(const std::vector<Eigen::Vector3f>& box, const Eigen::Matrix4f& view_proj, int width_px,
                          int height_px) {
  constexpr float kMinW = 1e-3f;
  std::vector<Eigen::Vector4f> clip(8);
  for (int c = 0; c < 8; ++c) clip[size_t(c)] = view_proj * box[size_t(c)].homogeneous();
  std::vector<Eigen::Vector3f> seen;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector4f& p = clip[size_t(c)];
    if (p.w() >= kMinW) seen.push_back(box[size_t(c)]);
    for (int bit : {1, 2, 4}) {  // each edge once, from its corner with the bit clear
      if (c & bit) continue;
      const Eigen::Vector4f& q = clip[size_t(c | bit)];
      if ((p.w() < kMinW) == (q.w() < kMinW)) continue;
      const float f = (kMinW - p.w()) / (q.w() - p.w());
      seen.push_back(box[size_t(c)] + f * (box[size_t(c | bit)] - box[size_t(c)]));
    }
  }
  // A cut point lies on w = kMinW (rounding may put it a hair behind): projected from there, not given up.
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(1e30f), hi = Eigen::Vector2f::Constant(-1e30f);
  for (const Eigen::Vector3f& q : seen) {
    const Eigen::Vector4f p = view_proj * q.homogeneous();
    const Eigen::Vector2f ndc = p.head<2>() / std::max(p.w(), 0.5f * kMinW);
    lo = lo.cwiseMin(ndc);
    hi = hi.cwiseMax(ndc);
  }
  if (seen.empty()) return {0, 0, 0, 0};
  return pixel_rect(lo, hi, width_px, height_px);
}

// Where a shadow can fall: the caster box (light clip-space xy) from the casters' depth nearest the sun,
// `near_z` (light clip space), away from the sun down to the ground plane (corners in the world). Receivers
// nearer the sun than every caster are lit, and nothing is drawn below the ground.
std::vector<Eigen::Vector3f> shadow_volume(const Eigen::Vector4f& box, float near_z, const Eigen::Matrix4f& light,
                                           float ground_z) {
  const Eigen::Matrix4f inverse = light.inverse();
  std::vector<Eigen::Vector3f> corners;
  for (float x : {box.x(), box.z()}) {
    for (float y : {box.y(), box.w()}) {
      const Eigen::Vector4f a = inverse * Eigen::Vector4f(x, y, near_z, 1), b = inverse * Eigen::Vector4f(x, y, 1, 1);
      const Eigen::Vector3f p = a.head<3>() / a.w(), q = b.head<3>() / b.w();
      corners.push_back(p);
      corners.push_back(p + (q - p) * ((p.z() - ground_z) / (p.z() - q.z())));
    }
  }
  return corners;
}

// Light clip-space depth of the casters' point nearest the sun, a margin nearer.
float near_depth(const std::vector<Eigen::Vector3f>& corners, const Eigen::Matrix4f& light) {
  float z = 1.0f;
  for (const Eigen::Vector3f& q : corners) z = std::min(z, (light * q.homogeneous()).z());
  return std::max(-1.0f, z - 0.01f);
}

// The ground (z = ground_z) under a light clip-space box: its corners traced along the light to the ground.
std::vector<Eigen::Vector3f> shadow_patch(const Eigen::Vector4f& box, const Eigen::Matrix4f& light, float ground_z) {
  const Eigen::Matrix4f inverse = light.inverse();
  std::vector<Eigen::Vector3f> corners;
  for (float x : {box.x(), box.z()}) {
    for (float y : {box.y(), box.w()}) {
      const Eigen::Vector4f a = inverse * Eigen::Vector4f(x, y, -1, 1), b = inverse * Eigen::Vector4f(x, y, 1, 1);
      const Eigen::Vector3f p = a.head<3>() / a.w(), q = b.head<3>() / b.w();
      corners.push_back(p + (q - p) * ((p.z() - ground_z) / (p.z() - q.z())));
    }
  }
  return corners;
}

bool empty(const PixelRect& r) { return r.width <= 0 || r.height <= 0; }

// The smallest rectangle holding both (an empty one adds nothing).
PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (empty(a)) return b;
  if (empty(b)) return a;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

// Intersection of two rectangles (empty: zero width or height).
PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// `outer` less `inner` (which lies inside it, or is empty): up to four bands, below, above, left and right.
std::vector<PixelRect> outside(const PixelRect& outer, const PixelRect& inner) {
  if (inner.width <= 0 || inner.height <= 0) return {outer};
  const int ox1 = outer.x + outer.width, oy1 = outer.y + outer.height;
  const int ix1 = inner.x + inner.width, iy1 = inner.y + inner.height;
  std::vector<PixelRect> bands = {{outer.x, outer.y, outer.width, inner.y - outer.y},
                                  {outer.x, iy1, outer.width, oy1 - iy1},
                                  {outer.x, inner.y, inner.x - outer.x, inner.height},
                                  {ix1, inner.y, ox1 - ix1, inner.height}};
  bands.erase(std::remove_if(bands.begin(), bands.end(), [](const PixelRect& r) { return r.width <= 0 || r.height <= 0; }),
              bands.end());
  return bands;
}

long area(const PixelRect& r) { return long(r.width) * long(r.height); }

// `outer` less every rectangle of `holes`: disjoint rectangles (none when the holes cover it).
std::vector<PixelRect> subtract(const PixelRect& outer, const std::vector<PixelRect>& holes) {
  std::vector<PixelRect> pieces = {outer};
  for (const PixelRect& hole : holes) {
    std::vector<PixelRect> left;
    for (const PixelRect& p : pieces) {
      const std::vector<PixelRect> rest = outside(p, intersect(p, hole));
      left.insert(left.end(), rest.begin(), rest.end());
    }
    pieces = std::move(left);
  }
  return pieces;
}

// Rectangles to redraw or multisample: each clipped to the frame, empty ones left out, and two joined where
// their union costs little more than both, `1 / slack_share` of the frame's pixels at most (each redrawn
// rectangle costs a pass over every mesh's vertices besides its pixels: about as much as 6000 pixels at 720p
// on llvmpipe, kRedrawSlackShare; a multisampled one only its pixels and two triangles more in the copy and
// the resolve, kLayerSlackShare).
constexpr long kRedrawSlackShare = 150, kLayerSlackShare = 10000;
std::vector<PixelRect> joined(const std::vector<PixelRect>& rects, int width_px, int height_px,
                              long slack_share = kRedrawSlackShare) {
  const long slack_px = long(width_px) * long(height_px) / slack_share;
  std::vector<PixelRect> out;
  for (const PixelRect& r : rects) {
    const PixelRect c = intersect(r, {0, 0, width_px, height_px});
    if (!empty(c)) out.push_back(c);
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < out.size() && !merged; ++i) {
      for (size_t j = i + 1; j < out.size() && !merged; ++j) {
        const PixelRect u = unite(out[i], out[j]);
        if (area(u) <= area(out[i]) + area(out[j]) + slack_px) {
          out[i] = u;
          out.erase(out.begin() + long(j));
          merged = true;
        }
      }
    }
  }
  return out;
}

// The same pixels as `rects`, in rectangles that do not overlap: each keeps only what the earlier ones
// left (outside()). A pixel of two multisampled layers would be drawn twice, the second time over the
// first's resolved picture (translucent discs blended twice).
std::vector<PixelRect> disjoint(const std::vector<PixelRect>& rects) {
  std::vector<PixelRect> out;
  for (const PixelRect& r : rects) {
    const std::vector<PixelRect> pieces = subtract(r, out);
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

}  // namespace

struct FrameRenderer::Impl {
  std::unique_ptr<GlDevice> owned_device;  // first member: destroyed last (the one-view constructor's own)
  GlDevice* device = nullptr;
  RenderSettings settings;
  std::optional<MeshBuffer> meshes;
  std::optional<DrawScene> scene;
  std::vector<std::unique_ptr<DrawScene>> companions;  // other runs in this view (overlay)
  Eigen::AlignedBox3d bounds;                           // of all of them
  FrameBatches companion_frame;
  std::vector<Batch> uncast;  // companions' trails: drawn, but cast no shadow (their cost, not their picture)
  Eigen::Vector2f fog_m = Eigen::Vector2f::Zero();  // where the fog starts and where it is the horizon (set_lighting)
  bool meshes_fogged = true;  // whether any mesh of this frame reaches into the fog (all_before_fog)
  ShadowMap* shadow_map = nullptr;  // the device's, when this view has shadows
  std::optional<FrameTargets> targets;
  std::optional<ShadowMap> static_shadows;  // the static casters' part of the shadow map (a still camera's)
  FrameBatches frame;
  std::vector<Batch> all_batches;
  std::vector<bool> tube_batch;  // per batch of all_batches: a path tube's
  // The kept frame (FrameTargets' background): everything static, drawn from this camera at this size with
  // this light, showing these static batches (trails as long as they were then).
  std::optional<CameraPose> background_camera;
  Eigen::Vector2i background_size = Eigen::Vector2i::Zero();
  Eigen::Matrix4f background_light = Eigen::Matrix4f::Zero();
  std::vector<Batch> background_batches;
  std::optional<CameraPose> last_camera;  // the last frame's
  // The kept static shadow map (static_shadows): drawn with this light, showing these static batches.
  Eigen::Matrix4f static_light = Eigen::Matrix4f::Zero();
  std::vector<Batch> static_shadow_batches;
  std::vector<std::pair<int, const DrawScene*>> trail_scenes;  // trail mesh id -> its run's scene
  // What the last frame drew over the kept frame and the kept static shadow map: the base's rectangles
  // (the moving meshes and their shadows), the device map's texels (the moving casters) and the map's
  // version after it, so the next frame copies the kept parts back only there.
  std::vector<PixelRect> moving_drawn;
  PixelRect moving_texels;
  int64_t map_version = -1;

  // all_batches in buffer order: [0, static_end) opaque static casters, [static_end, opaque_end) opaque
  // moving casters, [opaque_end, casters_end) translucent discs (moving casters), [casters_end, ground)
  // other runs' trails (static, cast no shadow), then the ground.
  struct Layout {
    size_t static_end = 0, opaque_end = 0, casters_end = 0, ground = 0;
  };
  Layout layout;

  // The multisampled layer: its disjoint rectangles, their bounds and the batches seen in them (by index in
  // all_batches).
  struct MeshLayer {
    std::vector<PixelRect> rects;
    PixelRect bounds;
    std::vector<bool> batches;
  };

  // Measured stages (measure_stages): the stage being charged and since when (process CPU seconds).
  RenderStageTimes* stage_times = nullptr;
  double RenderStageTimes::*stage = nullptr;
  double stage_since_s = 0.0;

  // Charges the CPU time since the last switch to the stage that ran (its GL work finished first), then
  // charges `next` (nullptr: none) from now.
  void switch_stage(double RenderStageTimes::*next) {
    if (!stage_times) return;
    glFinish();
    const double now_s = double(std::clock()) / CLOCKS_PER_SEC;
    if (stage) stage_times->*stage += now_s - stage_since_s;
    stage = next;
    stage_since_s = now_s;
  }

  float ground_z() const { return static_cast<float>(settings.ground_height_m); }

  // The sun's orthographic view: fitted tightly around the scene's bounds (and their shadows on the ground)
  // seen from the sun, so the shadow
  // map's texels are as small as they can be (thin trails keep solid shadows).
  Eigen::Matrix4f light_view_proj(const Eigen::Vector3d& airframe_m) const {
    const Eigen::AlignedBox3d& b = bounds;
    const double radius = 0.5 * b.diagonal().norm() + 0.5;
    if (radius > kMaxShadowRadius_m) {
      // Large flights: a window around the airframe, snapped to texels so its shadow edge does not crawl.
      const double texel = 2.0 * kMaxShadowRadius_m / kShadowMapSize_px;
      const Eigen::Vector3f c = ((airframe_m / texel).array().round().matrix() * texel).cast<float>();
      const auto r = static_cast<float>(kMaxShadowRadius_m);
      return ortho(-r, r, -r, r, 0.0f, 4.0f * r) * look_at(c + kTowardsSun * (2.0f * r), c, Eigen::Vector3f::UnitX());
    }
    const Eigen::Vector3f c = b.center().cast<float>();
    const auto r = static_cast<float>(radius);
    const Eigen::Matrix4f view = look_at(c + kTowardsSun * (2.0f * r), c, Eigen::Vector3f::UnitX());
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (int k = 0; k < 8; ++k) {
      // Each corner and where its shadow falls on the ground (the receivers must be inside the depth range).
      const Eigen::Vector3f corner = b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)).cast<float>();
      const Eigen::Vector3f on_ground = corner - kTowardsSun * ((corner.z() - ground_z()) / kTowardsSun.z());
      for (const Eigen::Vector3f& p : {corner, on_ground}) {
        const Eigen::Vector3f v = (view * p.homogeneous()).head<3>();
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    const float m = 0.1f;  // metres of margin
    return ortho(lo.x() - m, hi.x() + m, lo.y() - m, hi.y() + m, -hi.z() - m, -lo.z() + m) * view;
  }

  // Batches [begin, end) into `map` (the device's shadow map or the kept static one), cleared first if `clear`.
  void draw_shadows(ShadowMap& map, const Eigen::Matrix4f& light, size_t begin, size_t end, bool clear) {
    switch_stage(&RenderStageTimes::shadows_s);
    map.bind_for_drawing();
    glDisable(GL_SCISSOR_TEST);
    if (clear) glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glFrontFace(GL_CCW);
    ShaderProgram& depth_program = device->depth_program();
    depth_program.use();
    depth_program.set("u_light_view_proj", light);
    meshes->draw(begin, end);
    glDisable(GL_POLYGON_OFFSET_FILL);
    switch_stage(&RenderStageTimes::view_s);
  }

  // The lit meshes' program with the shadow lookup (`shadowed`, when the view has shadows) or without it,
  // and with the fog when a mesh reaches into it.
  ShaderProgram& mesh_program(bool shadowed) const {
    return device->mesh_program(shadowed && settings.shadows, meshes_fogged);
  }

  // The lit programs this view uses, the ground's or the meshes', with and without the fog and the shadow
  // lookup (the ground's only with a shadow map).
  std::vector<ShaderProgram*> lit_programs(bool ground) const {
    std::vector<ShaderProgram*> out;
    for (bool fog : {false, true}) {
      for (bool shadows : {false, true}) {
        if (ground && (!shadows || shadow_map)) out.push_back(&device->ground_program(shadows, fog));
        if (!ground && (!shadows || settings.shadows)) out.push_back(&device->mesh_program(shadows, fog));
      }
    }
    return out;
  }

  void set_lighting(const Eigen::Matrix4f& view_proj, const Eigen::Matrix4f& light, const Eigen::Vector3f& eye_m,
                    double distance_m) {
    // Fog from well behind the subject to the horizon colour, long before the ground plane ends.
    const auto fog_start_m = static_cast<float>(std::max(30.0, 3.0 * distance_m));
    const Eigen::Vector2f fog(fog_start_m, std::min(1800.0f, 6.0f * fog_start_m));
    fog_m = fog;
    meshes_fogged = !all_before_fog(bound_corners(all_batches, 0, layout.ground, *meshes), eye_m, fog_start_m);
    const float bias = shadow_map ? 1.0f / float(shadow_map->size()) : 0.0f;
    if (shadow_map) shadow_map->bind_texture(GL_TEXTURE0);
    const std::vector<ShaderProgram*> ground = lit_programs(true);
    std::vector<ShaderProgram*> lit = lit_programs(false);
    lit.insert(lit.end(), ground.begin(), ground.end());
    for (ShaderProgram* p : lit) {
      p->use();
      p->set("u_view_proj", view_proj);
      p->set("u_light_view_proj", light);
      p->set("u_light_dir", kTowardsSun);
      p->set("u_eye", eye_m);
      p->set("u_horizon", kHorizon);
      p->set("u_fog_m", fog);
      p->set("u_shadow_bias", bias);
      p->set("u_ground_z", ground_z());
    }
    // The ground's lighting in linear light (as shade() in the mesh shader, with the normal +z).
    const Eigen::Vector3f ambient(0.36f, 0.40f, 0.48f);
    const Eigen::Vector3f sun = Eigen::Vector3f(1.0f, 0.96f, 0.90f) * (0.85f * kTowardsSun.z());
    for (ShaderProgram* p : ground) {
      p->use();
      p->set("u_ground_ambient", ambient);
      p->set("u_ground_sun", sun);
      p->set("u_ground_lit", Eigen::Vector3f((ambient + sun).cwiseSqrt()));
    }
  }

  // The picture inside `region` (frame pixels, GL rows) afresh: sky, ground, the ground's shadow patch and
  // the meshes (multisampled), with `casters_end` batches in the shadow map; static ones only or, `moving`,
  // all. Each pixel gets what one pass over the whole frame gives it (llvmpipe shades a pixel the same
  // whatever the scissor), so a region drawn over the kept frame joins it without a seam.
  void draw_region(const PixelRect& region, bool moving, const Eigen::Matrix4f& view_proj,
                   const Eigen::Matrix4f& light, int width_px, int height_px) {
    if (empty(region)) return;
    const Layout& l = layout;
    const size_t opaque_end = moving ? l.opaque_end : l.static_end, casters_end = moving ? l.casters_end : l.static_end;
    targets->bind_for_drawing();
    glFrontFace(GL_CW);  // the image is drawn upside down
    glEnable(GL_SCISSOR_TEST);
    glScissor(region.x, region.y, region.width, region.height);
    glClearColor(kHorizon.x(), kHorizon.y(), kHorizon.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sky_pass(view_proj, width_px, height_px, region);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    std::vector<Eigen::Vector3f> casters = bound_corners(all_batches, 0, casters_end, *meshes);
    const Eigen::Vector4f box = light_box(casters, light);
    const PixelRect clear_rows = rows_before_fog(view_proj, ground_z(), fog_m.x(), width_px, height_px);
    PixelRect shadowed;
    std::vector<PixelRect> patches;
    if (shadow_map && !casters.empty()) {
      // The ground with the shadow lookup where shadows can fall on it (the screen rectangles of each caster's
      // shadow on the ground plane), without it around: the same ground quad (the same interpolated
      // positions, so where no shadow falls the same pixels), each pixel shaded once. Neither part writes
      // depth: the meshes (clipped at the ground plane) come over them.
      for (const PixelRect& whole_patch : ground_patches(casters_end, light, view_proj, width_px, height_px)) {
        const PixelRect patch = intersect(region, whole_patch);
        if (empty(patch)) continue;
        patches.push_back(patch);
        draw_ground(patch, true, clear_rows);
      }
      shadowed = screen_rect(shadow_volume(box, near_depth(casters, light), light, ground_z()), view_proj, width_px,
                             height_px);
    }
    for (const PixelRect& r : subtract(region, patches)) draw_ground(r, false, clear_rows);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    std::vector<std::pair<size_t, size_t>> drawn = {{0, opaque_end}, {l.casters_end, l.ground}};
    if (moving) drawn.emplace_back(l.opaque_end, l.casters_end);  // the discs
    const PixelRect whole{0, 0, width_px, height_px};
    const MeshLayer layer = mesh_layer(drawn, view_proj, intersect(whole, region), width_px, height_px);
    const int bands = layer.rects.empty() ? 0 : targets->begin_layer(layer.rects);  // one, unless a large frame's layer is taller than the buffer
    for (int b = 0; b < bands; ++b) {
      switch_stage(&RenderStageTimes::resolve_s);
      targets->begin_band(b);
      switch_stage(&RenderStageTimes::view_s);
      mesh_pass(opaque_end, moving ? l.casters_end : l.opaque_end, layer, intersect(layer.bounds, shadowed));
      switch_stage(&RenderStageTimes::resolve_s);
      targets->end_band();
      switch_stage(&RenderStageTimes::view_s);
    }
    targets->bind_for_drawing();
  }

  // The ground quad inside `r` (scissor on), with the shadow lookup or without it, and without the fog in
  // `clear_rows` (rows_before_fog), where it would add nothing.
  void draw_ground(const PixelRect& r, bool shadows, const PixelRect& clear_rows) const {
    const PixelRect clear = intersect(r, clear_rows);
    std::vector<PixelRect> fogged = subtract(r, {clear});
    for (const PixelRect& part : fogged) {
      device->ground_program(shadows, true).use();
      glScissor(part.x, part.y, part.width, part.height);
      meshes->draw(layout.ground, layout.ground + 1);
    }
    if (empty(clear)) return;
    device->ground_program(shadows, false).use();
    glScissor(clear.x, clear.y, clear.width, clear.height);
    meshes->draw(layout.ground, layout.ground + 1);
  }

  // Opaque meshes [0, opaque_end) and [casters_end, ground) (other runs' trails, which cast no shadow),
  // then the translucent discs [layout.opaque_end, discs_end) over everything opaque, without writing depth;
  // all inside `layer` and the band being drawn (targets->scissor). The shadow lookup runs only inside `shadowed` (where the
  // shadow volume is on screen): the opaque meshes are drawn there with it, and in the rest of the layer
  // (up to four bands around it) without it, so each pixel is rasterised once: with MSAA every
  // rasterised block costs four samples' depth tests and writes. The discs, next to the casters, always
  // look it up.
  void mesh_pass(size_t opaque_end, size_t discs_end, const MeshLayer& layer, const PixelRect& shadowed) {
    const size_t casters_end = layout.casters_end, ground = layout.ground;
    glEnable(GL_CLIP_DISTANCE0);  // at the ground plane (kMeshVertex)
    glEnable(GL_SCISSOR_TEST);
    ShaderProgram& lit = mesh_program(true);
    ShaderProgram& plain = mesh_program(false);
    lit.use();
    lit.set("u_clip_at_ground", 1);
    lit.set("u_disc", 0);
    if (!empty(shadowed) && targets->scissor(shadowed)) {
      draw_masked(0, opaque_end, layer.batches);
      draw_masked(casters_end, ground, layer.batches);
    }
    plain.use();
    plain.set("u_clip_at_ground", 1);
    plain.set("u_disc", 0);
    for (const PixelRect& r : outside(layer.bounds, shadowed)) {
      if (!targets->scissor(r)) continue;
      draw_masked(0, opaque_end, layer.batches);
      draw_masked(casters_end, ground, layer.batches);
    }
    if (layout.opaque_end < discs_end && targets->scissor(layer.bounds)) {
      lit.use();
      lit.set("u_clip_at_ground", 1);
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      lit.set("u_disc", 1);
      draw_masked(layout.opaque_end, discs_end, layer.batches);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_SCISSOR_TEST);
  }

  // Where the shadows of casters [0, casters_end) can fall on the ground, in disjoint rectangles of the whole
  // frame (GL rows): each mesh instance's, and each run of a tube's segments (a tube's one rectangle would be
  // much of the frame once a path runs across it), joined where that costs little. Found for the whole frame
  // whatever the region drawn, so a pixel gets the same program in a region as in the whole frame.
  std::vector<PixelRect> ground_patches(size_t casters_end, const Eigen::Matrix4f& light,
                                        const Eigen::Matrix4f& view_proj, int width_px, int height_px) const {
    std::vector<PixelRect> rects;
    for (size_t b = 0; b < casters_end; ++b) {
      for (const std::vector<Eigen::Vector3f>& corners : world_boxes(all_batches[b])) {
        rects.push_back(screen_rect(shadow_patch(light_box(corners, light), light, ground_z()), view_proj,
                                    width_px, height_px));
      }
    }
    return disjoint(joined(rects, width_px, height_px));
  }

  // The static batches (in buffer order: static casters, then other runs' trails).
  std::vector<Batch> static_batches() const {
    std::vector<Batch> out(all_batches.begin(), all_batches.begin() + long(layout.static_end));
    out.insert(out.end(), all_batches.begin() + long(layout.casters_end), all_batches.begin() + long(layout.ground));
    return out;
  }

  // A static batch that changed from one list of static batches to the next the only way that keeps what was
  // drawn of it: a trail grown. Its index and its new segments' box corners (world).
  struct Growth {
    size_t index = 0;
    std::vector<Eigen::Vector3f> corners;
  };

  // How `now` grew from `then` (both static_batches()): std::nullopt when anything else changed, a trail
  // shortened included (its shadow cannot be taken out of a kept shadow map).
  std::optional<std::vector<Growth>> static_growth(const std::vector<Batch>& now, const std::vector<Batch>& then) const {
    if (now.size() != then.size()) return std::nullopt;
    std::vector<Growth> grown;
    for (size_t i = 0; i < now.size(); ++i) {
      const Batch &a = then[i], &b = now[i];
      if (a.mesh != b.mesh || a.first_index != b.first_index || a.instances.size() != b.instances.size()) return std::nullopt;
      for (size_t k = 0; k < a.instances.size(); ++k) {
        if (a.instances[k].model != b.instances[k].model || a.instances[k].color_rgba != b.instances[k].color_rgba) {
          return std::nullopt;
        }
      }
      if (a.index_count == b.index_count) continue;
      const auto owner = std::find_if(trail_scenes.begin(), trail_scenes.end(), [&](const auto& e) { return e.first == b.mesh; });
      if (owner == trail_scenes.end() || a.index_count < 0 || b.index_count < a.index_count || a.instances.size() != 1) {
        return std::nullopt;
      }
      std::vector<Eigen::Vector3f> corners = box_corners(owner->second->trail_bounds(a.index_count, b.index_count));
      for (Eigen::Vector3f& c : corners) c = (a.instances[0].model * c.homogeneous()).head<3>();
      grown.push_back({i, std::move(corners)});
    }
    return grown;
  }

  // Where the static part of the picture changed since the kept frame: the trails' new segments and their
  // shadows. No rectangle when nothing did; std::nullopt (the frame drawn afresh) when anything else changed.
  std::optional<std::vector<PixelRect>> static_damage(const std::vector<Batch>& now, const Eigen::Matrix4f& view_proj,
                                                      const Eigen::Matrix4f& light, int width_px, int height_px) const {
    const std::optional<std::vector<Growth>> grown = static_growth(now, background_batches);
    if (!grown) return std::nullopt;
    std::vector<PixelRect> damage;
    std::vector<std::vector<Eigen::Vector3f>> receivers;
    for (const Growth& g : *grown) {
      damage.push_back(screen_rect(g.corners, view_proj, width_px, height_px));
      if (shadow_map && g.index < layout.static_end) {  // a caster: its shadow on every receiver
        if (receivers.empty()) receivers = receiver_boxes();
        const std::vector<PixelRect> shadow = shadow_rects(g.corners, light, view_proj, width_px, height_px, receivers);
        damage.insert(damage.end(), shadow.begin(), shadow.end());
      }
    }
    return joined(damage, width_px, height_px);
  }

  // The device's shadow map holding the static casters alone, from the kept static map (static_shadows),
  // which lives in light space and so survives camera motion: brought up to `now` by drawing the grown
  // trails into it again (the same depths where they were, the nearest wins), or all static casters afresh
  // when the light or anything else changed; then copied into the map the shaders read only where it changed
  // and where the last frame's moving casters wrote.
  void keep_static_shadows(const std::vector<Batch>& now, const Eigen::Matrix4f& light) {
    if (!static_shadows) {
      static_shadows.emplace(shadow_map->size());
      shadow_map->bind_texture(GL_TEXTURE0);  // making the copy bound its texture in the map's place
    }
    const std::optional<std::vector<Growth>> grown =
        static_light == light ? static_growth(now, static_shadow_batches) : std::nullopt;
    if (!grown) draw_shadows(*static_shadows, light, 0, layout.static_end, true);
    std::vector<Eigen::Vector3f> grown_corners;
    for (const Growth& g : grown ? *grown : std::vector<Growth>{}) {
      if (g.index >= layout.static_end) continue;  // other runs' trails cast no shadow
      draw_shadows(*static_shadows, light, g.index, g.index + 1, false);
      grown_corners.insert(grown_corners.end(), g.corners.begin(), g.corners.end());
    }
    restore_static_shadows(texel_rect(light_box(grown_corners, light), shadow_map->size()), !grown);
    static_light = light;
    static_shadow_batches = now;
  }

  // The moving casters into the device's map (which holds the static ones), remembering where they wrote.
  void draw_moving_shadows(const Eigen::Matrix4f& light) {
    const Layout& l = layout;
    draw_shadows(*shadow_map, light, l.static_end, l.casters_end, false);
    moving_texels = texel_rect(light_box(bound_corners(all_batches, l.static_end, l.casters_end, *meshes), light),
                               shadow_map->size());
    map_version = shadow_map->version();
  }

  // The tube meshes' runs of segments (DrawScene::tube_boxes), of this view's runs.
  std::vector<Eigen::AlignedBox3f> tube_boxes(const Batch& b) const {
    constexpr int kSegmentsPerBox = 2;
    std::vector<Eigen::AlignedBox3f> boxes = scene->tube_boxes(b.mesh, b.index_count, kSegmentsPerBox);
    for (size_t c = 0; c < companions.size() && boxes.empty(); ++c) {
      boxes = companions[c]->tube_boxes(b.mesh, b.index_count, kSegmentsPerBox);
    }
    return boxes;
  }

  // Corners (world) of boxes around every static mesh a shadow can fall on: the static casters and other
  // runs' trails; a tube as runs of its segments (its whole box would reach from the sky to the ground).
  std::vector<std::vector<Eigen::Vector3f>> receiver_boxes() const {
    std::vector<std::vector<Eigen::Vector3f>> out;
    for (size_t b = 0; b < layout.ground; ++b) {
      if (b == layout.static_end) b = layout.casters_end;
      if (b >= layout.ground) break;
      for (std::vector<Eigen::Vector3f>& corners : world_boxes(all_batches[b])) out.push_back(std::move(corners));
    }
    return out;
  }

  // Corners (world) of boxes around a batch: one per instance of its mesh, or of each run of a tube's
  // segments.
  std::vector<std::vector<Eigen::Vector3f>> world_boxes(const Batch& batch) const {
    std::vector<Eigen::AlignedBox3f> boxes = tube_boxes(batch);
    if (boxes.empty()) boxes = {meshes->bounds(batch.mesh)};
    std::vector<std::vector<Eigen::Vector3f>> out;
    for (const Instance& i : batch.instances) {
      for (const Eigen::AlignedBox3f& box : boxes) {
        std::vector<Eigen::Vector3f> corners = box_corners(box);
        for (Eigen::Vector3f& c : corners) c = (i.model * c.homogeneous()).head<3>();
        out.push_back(std::move(corners));
      }
    }
    return out;
  }

  // Where batches of `ranges` can be on screen within `region`: a rectangle per instance of each mesh, a
  // tube's per run of its segments (its whole box would be much of the frame), joined where that costs
  // little and made disjoint, so that only those pixels are multisampled (one rectangle around everything
  // drawn is most of the frame once the path tubes run across it); the batches seen there are drawn once
  // over all of them (a mesh draws only inside its own rectangles), not once per rectangle.
  MeshLayer mesh_layer(const std::vector<std::pair<size_t, size_t>>& ranges, const Eigen::Matrix4f& view_proj,
                       const PixelRect& region, int width_px, int height_px) const {
    MeshLayer layer{{}, {0, 0, 0, 0}, std::vector<bool>(all_batches.size(), false)};
    std::vector<PixelRect> seen;
    for (const auto& [begin, end] : ranges) {
      for (size_t b = begin; b < end; ++b) {
        for (const std::vector<Eigen::Vector3f>& corners : world_boxes(all_batches[b])) {
          const PixelRect r = intersect(region, box_screen_rect(corners, view_proj, width_px, height_px));
          if (empty(r)) continue;
          seen.push_back(r);
          layer.batches[b] = true;
        }
      }
    }
    layer.rects = disjoint(joined(seen, width_px, height_px, kLayerSlackShare));
    for (const PixelRect& r : layer.rects) layer.bounds = unite(layer.bounds, r);
    return layer;
  }

  // Batches [begin, end) that `mask` holds, in order (runs of them in one call). The path tubes with their
  // back faces culled: hidden behind their front faces but for a sliver at their open ends, and half a
  // tube's many small triangles, each rasterised with every sample.
  void draw_masked(size_t begin, size_t end, const std::vector<bool>& mask) const {
    for (size_t b = begin; b < end;) {
      if (!mask[b]) {
        ++b;
        continue;
      }
      size_t e = b;
      while (e < end && mask[e] && tube_batch[e] == tube_batch[b]) ++e;
      if (tube_batch[b]) glEnable(GL_CULL_FACE);
      meshes->draw(b, e);
      glDisable(GL_CULL_FACE);
      b = e;
    }
  }

  bool batch_is_tube(const Batch& b) const {
    if (scene->is_tube(b.mesh)) return true;
    for (const auto& c : companions) {
      if (c->is_tube(b.mesh)) return true;
    }
    return false;
  }

  // Where the shadow of casters (their bounds' corners in the world) can fall on screen: the ground under
  // their box seen from the sun, and each receiver's part inside their shadow volume (that box, from the
  // casters' depth nearest the sun away from it), the light-space box of both. Rectangles of each, rather
  // than one from the casters down to the ground: with the sun's slant that is much of the frame, redrawn
  // with MSAA and shadow lookups where nothing changed.
  std::vector<PixelRect> shadow_rects(const std::vector<Eigen::Vector3f>& corners, const Eigen::Matrix4f& light,
                                      const Eigen::Matrix4f& view_proj, int width_px, int height_px,
                                      const std::vector<std::vector<Eigen::Vector3f>>& receivers) const {
    const Eigen::Vector4f box = light_box(corners, light);
    const float near_z = near_depth(corners, light);
    std::vector<PixelRect> out = {screen_rect(shadow_patch(box, light, ground_z()), view_proj, width_px, height_px)};
    const Eigen::Matrix4f inverse = light.inverse();
    for (const std::vector<Eigen::Vector3f>& receiver : receivers) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
      for (const Eigen::Vector3f& c : receiver) {
        const Eigen::Vector3f p = (light * c.homogeneous()).head<3>();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      lo = lo.cwiseMax(Eigen::Vector3f(box.x(), box.y(), near_z));
      hi = hi.cwiseMin(Eigen::Vector3f(box.z(), box.w(), 1e30f));
      if ((lo.array() > hi.array()).any()) continue;
      std::vector<Eigen::Vector3f> part;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector4f q = inverse * Eigen::Vector4f(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z(), 1);
        part.push_back(q.head<3>() / q.w());
      }
      out.push_back(screen_rect(part, view_proj, width_px, height_px));
    }
    return out;
  }

  // Where the moving meshes and their shadows are on screen: the part of the frame drawn anew each frame.
  std::vector<PixelRect> moving_rects(const Eigen::Matrix4f& view_proj, const Eigen::Matrix4f& light, int width_px,
                                      int height_px) const {
    const std::vector<Eigen::Vector3f> corners = bound_corners(all_batches, layout.static_end, layout.casters_end, *meshes);
    std::vector<PixelRect> rects = {screen_rect(corners, view_proj, width_px, height_px)};
    if (shadow_map && !corners.empty()) {
      const std::vector<PixelRect> shadow = shadow_rects(corners, light, view_proj, width_px, height_px, receiver_boxes());
      rects.insert(rects.end(), shadow.begin(), shadow.end());
    }
    return joined(rects, width_px, height_px);
  }

  // The frame, from the kept one where the camera and the light stood still: the static part is redrawn
  // only where it changed (a trail grew) and kept, then the moving meshes are drawn over it, everything
  // inside their rectangles (theirs and their shadow's on each receiver). A camera that moved since the last
  // frame changes every pixel: the frame is drawn once, all of it, and nothing is kept of it (the next still
  // frame draws the static part afresh). Any other change draws the static part afresh too.
  // The static casters' shadow map is kept whatever the camera does (keep_static_shadows): each frame copies
  // it back where the last frame's moving casters wrote and adds this frame's, the same depths as all of them
  // drawn at once (the nearest wins whatever the order). Copies of the kept frame and map, like the
  // redrawing, cover only what changed: whole, they would be a quarter of the render thread's time (perf).
  void draw_frame(const CameraPose& camera, const Eigen::Matrix4f& view_proj, const Eigen::Matrix4f& light,
                  int width_px, int height_px) {
    const PixelRect whole{0, 0, width_px, height_px};
    if (!settings.keep_still_frame || !targets->keeps_background()) {
      if (shadow_map) draw_shadows(*shadow_map, light, 0, layout.casters_end, true);
      draw_region(whole, true, view_proj, light, width_px, height_px);
      return;
    }
    std::vector<Batch> now = static_batches();
    if (shadow_map) keep_static_shadows(now, light);
    const bool moved = last_camera && !same_pose(camera, *last_camera);
    last_camera = camera;
    if (moved) {
      background_camera.reset();
      if (shadow_map) draw_moving_shadows(light);
      draw_region(whole, true, view_proj, light, width_px, height_px);
      return;
    }
    const bool same = targets->has_background() && background_camera && width_px == background_size.x() &&
                      height_px == background_size.y() && same_pose(camera, *background_camera) &&
                      light == background_light;
    const std::optional<std::vector<PixelRect>> damage =
        same ? static_damage(now, view_proj, light, width_px, height_px) : std::nullopt;
    if (damage) targets->restore_background(moving_drawn);  // the rest of the base still is the kept frame
    if (!damage || !damage->empty()) {
      const std::vector<PixelRect> redrawn = damage ? *damage : std::vector<PixelRect>{whole};
      for (const PixelRect& r : redrawn) draw_region(r, false, view_proj, light, width_px, height_px);
      targets->save_background(redrawn);
      background_camera = camera;
      background_size = {width_px, height_px};
      background_light = light;
      background_batches = std::move(now);
    }
    moving_drawn = moving_rects(view_proj, light, width_px, height_px);
    if (moving_drawn.empty()) return;
    if (shadow_map) draw_moving_shadows(light);
    for (const PixelRect& r : moving_drawn) draw_region(r, true, view_proj, light, width_px, height_px);
  }

  // The device's shadow map back to the kept static casters' alone: the texels the moving casters wrote last
  // frame and `changed` (where the kept map changed) copied from it, or all of it when `all` or when anything
  // else wrote the map since (another view on the device).
  void restore_static_shadows(const PixelRect& changed, bool all) {
    switch_stage(&RenderStageTimes::shadows_s);
    if (all || shadow_map->version() != map_version) {
      shadow_map->copy_from(*static_shadows);
    } else {
      shadow_map->copy_from(*static_shadows, unite(moving_texels, changed));
    }
    moving_texels = {0, 0, 0, 0};
    map_version = shadow_map->version();
    switch_stage(&RenderStageTimes::view_s);
  }

  static bool same_pose(const CameraPose& a, const CameraPose& b) {
    return a.eye_m == b.eye_m && a.target_m == b.target_m && a.up == b.up && a.fov_deg == b.fov_deg &&
           a.orthographic == b.orthographic && a.ortho_half_height_m == b.ortho_half_height_m;
  }

  // Sky, without depth, only in the rows above the horizon (often none: a CPU rasteriser pays for every
  // pixel a full-screen pass touches), within `region`.
  void sky_pass(const Eigen::Matrix4f& view_proj, int width_px, int height_px, const PixelRect& region) {
    const Eigen::Matrix4f inverse_view_proj = view_proj.inverse();
    const auto [lo, hi] = sky_rows(inverse_view_proj, height_px);
    const PixelRect rows = intersect(region, {0, lo, width_px, hi - lo});
    if (empty(rows)) return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(rows.x, rows.y, rows.width, rows.height);
    ShaderProgram& sky = device->sky_program();
    sky.use();
    sky.set("u_inverse_view_proj", inverse_view_proj);
    sky.set("u_viewport_px", Eigen::Vector2f(float(width_px), float(height_px)));
    sky.set("u_horizon", kHorizon);
    sky.set("u_zenith", kZenith);
    sky.set("u_below_ground", kBelowGround);
    sky.set("u_ground_z", ground_z());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
  }
};

Eigen::Vector3d sun_direction() { return kTowardsSun.cast<double>(); }

FrameRenderer::FrameRenderer(const RenderSettings& settings, const Airframe& airframe,
                             const TrajectorySampler& trajectory)
    : impl_(std::make_unique<Impl>()) {
  impl_->owned_device = std::make_unique<GlDevice>(settings.backend);
  init(*impl_->owned_device, settings, airframe, trajectory, {});
}

FrameRenderer::FrameRenderer(GlDevice& device, const RenderSettings& settings, const Airframe& airframe,
                             const TrajectorySampler& trajectory, const std::vector<OverlayRun>& companions)
    : impl_(std::make_unique<Impl>()) {
  init(device, settings, airframe, trajectory, companions);
}

void FrameRenderer::init(GlDevice& device, const RenderSettings& settings, const Airframe& airframe,
                         const TrajectorySampler& trajectory, const std::vector<OverlayRun>& companions) {
  Impl& m = *impl_;
  m.device = &device;
  device.make_current();
  m.settings = settings;
  m.meshes.emplace();
  m.scene.emplace(
      settings, airframe, trajectory, [&m](const MeshData& mesh) { return m.meshes->add(mesh); },
      [&device](const std::string& path) { return device.mesh_file(path); });
  m.bounds = m.scene->bounds();
  for (const OverlayRun& c : companions) {
    m.companions.push_back(std::make_unique<DrawScene>(
        c.settings, c.airframe, *c.trajectory, [&m](const MeshData& mesh) { return m.meshes->add(mesh); },
        [&device](const std::string& path) { return device.mesh_file(path); }));
    m.bounds.extend(m.companions.back()->bounds());
  }
  m.meshes->upload();
  if (settings.shadows) m.shadow_map = &device.shadow_map();
  m.targets.emplace();
  if (m.scene->trail_mesh() >= 0) m.trail_scenes.emplace_back(m.scene->trail_mesh(), &*m.scene);
  for (const auto& c : m.companions) {
    if (c->trail_mesh() >= 0) m.trail_scenes.emplace_back(c->trail_mesh(), c.get());
  }
}

FrameRenderer::~FrameRenderer() {
  impl_->device->make_current();
  impl_->targets.reset();
  impl_->meshes.reset();
}

std::string FrameRenderer::backend_description() const { return impl_->device->description(); }

void FrameRenderer::render(double t_s, const CameraPose& camera, int width_px, int height_px, Image& out) {
  if (out.width != width_px || out.height != height_px) out = Image(width_px, height_px);
  render_into(t_s, camera, {0, 0, width_px, height_px}, out);
}

void FrameRenderer::render_into(double t_s, const CameraPose& camera, const PixelRect& rect, Image& out) {
  Impl& m = *impl_;
  m.device->make_current();
  const int width_px = rect.width, height_px = rect.height;
  const int64_t frame_px = int64_t(width_px) * height_px;
  const int band_px = frame_px <= m.settings.msaa_layer_max_pixels
                          ? int(frame_px)
                          : std::min(m.settings.msaa_band_max_pixels, m.settings.msaa_layer_max_pixels);
  TargetPrograms programs;
  if (m.settings.fxaa) programs.fxaa = &m.device->fxaa_program();
  if (!m.settings.msaa_whole_frame && m.settings.msaa_samples > 1) {
    programs.layer_copy = &m.device->layer_copy_program();
    programs.layer_resolve = &m.device->layer_resolve_program();
  }
  m.targets->ensure(width_px, height_px, m.settings.msaa_samples, programs, !m.settings.msaa_whole_frame, band_px);

  // One instance upload per frame, in buffer order (Impl::Layout): what stays, what moves, the ground. Every
  // mesh before the ground but other runs' trails casts shadows: a spinning propeller's disc shadow is what
  // makes the airframe's shadow readable from the back of the room.
  m.scene->batches_at(t_s, camera.eye_m, m.frame);
  m.uncast.clear();
  for (const auto& c : m.companions) {  // their ground is the view's: only their meshes are added
    c->batches_at(t_s, camera.eye_m, m.companion_frame);
    for (Batch& b : m.companion_frame.opaque) (b.mesh == c->trail_mesh() ? m.uncast : m.frame.opaque).push_back(b);
    m.frame.blended.insert(m.frame.blended.end(), m.companion_frame.blended.begin(), m.companion_frame.blended.end());
  }
  m.all_batches.clear();
  for (bool moving : {false, true}) {
    for (const Batch& b : m.frame.opaque) {
      if (b.moving == moving) m.all_batches.push_back(b);
    }
    if (!moving) m.layout.static_end = m.all_batches.size();
  }
  m.layout.opaque_end = m.all_batches.size();
  m.all_batches.insert(m.all_batches.end(), m.frame.blended.begin(), m.frame.blended.end());
  m.layout.casters_end = m.all_batches.size();
  m.all_batches.insert(m.all_batches.end(), m.uncast.begin(), m.uncast.end());
  m.layout.ground = m.all_batches.size();
  m.all_batches.push_back(m.frame.ground);
  m.meshes->set_batches(m.all_batches);
  m.tube_batch.clear();
  for (const Batch& b : m.all_batches) m.tube_batch.push_back(m.batch_is_tube(b));

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // thin blades and discs are seen from both sides
  glCullFace(GL_BACK);      // but a path tube's back faces are hidden (draw_masked)
  const Eigen::Matrix4f light = m.light_view_proj(m.frame.airframe_position_m);
  // The image is drawn upside down (projection flipped in y) so that GL's bottom-up read-back is already in
  // top-row-first order; the flip mirrors the winding, hence GL_CW front faces.
  m.targets->bind_for_drawing();
  glFrontFace(GL_CW);
  const double distance_m = std::max(1e-3, (camera.eye_m - camera.target_m).norm());
  const double near_m = std::clamp(0.01 * distance_m, 0.02, 1.0);
  const Eigen::Matrix4f flip = Eigen::Vector4f(1, -1, 1, 1).asDiagonal();
  const Eigen::Matrix4f view_proj =
      flip * projection_matrix(camera, double(width_px) / double(height_px), near_m, kFar_m) * view_matrix(camera);
  m.set_lighting(view_proj, light, camera.eye_m.cast<float>(), distance_m);
  // Sky and ground first (with layered MSAA once per pixel), then the meshes (multisampled) over them,
  // clipped at the ground plane. The ground drawn after the meshes and depth-tested against them would hide
  // a strip of their base where its interpolated depth erred (a wall's foot, the axes).
  m.switch_stage(&RenderStageTimes::view_s);
  m.draw_frame(camera, view_proj, light, width_px, height_px);
  m.switch_stage(&RenderStageTimes::readback_s);
  m.targets->read(out, rect.x, rect.y);
  m.switch_stage(nullptr);
}

void FrameRenderer::measure_stages(RenderStageTimes* times) { impl_->stage_times = times; }

}  // namespace rotorlab
