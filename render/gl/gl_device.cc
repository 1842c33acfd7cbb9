#include "render/gl/gl_device.h"

#include "render/gl/gl_targets.h"
#include "render/gl/shader.h"
#include "render/gl/shader_sources.h"

namespace rotorlab {
namespace {

// The device current on this thread: make_current() skips the backend call (and glad's reload) then.
thread_local const GlDevice* t_current = nullptr;

void bind_shadow_sampler(ShaderProgram& p) {
  p.use();
  p.set("u_shadow_map", 0);
}

std::string lighting(bool shadows, bool fog) {
  return std::string("#version 330 core\n#define ROTORLAB_SHADOWS ") + (shadows ? "1" : "0") +
         "\n#define ROTORLAB_FOG " + (fog ? "1" : "0") + "\n" + shaders::kLighting;
}

// A lit program of kMeshVertex and `fragment` (appended to the lighting), made on first use.
ShaderProgram& lit_program(std::unique_ptr<ShaderProgram>& p, bool shadows, bool fog, const char* fragment,
                           const char* name) {
  if (!p) {
    p = std::make_unique<ShaderProgram>(shaders::kMeshVertex, lighting(shadows, fog) + fragment, name);
    bind_shadow_sampler(*p);
  }
  return *p;
}

}  // namespace

GlDevice::GlDevice(GlBackendKind backend, int cpu_raster_threads, const std::vector<std::string>& mesh_files)
    : context_(create_gl_context(backend, cpu_raster_threads)), mesh_files_(mesh_files), backend_(backend) {
  t_current = this;
  sky_program_ = std::make_unique<ShaderProgram>(shaders::kSkyVertex, shaders::kSkyFragment, "sky");
  depth_program_ = std::make_unique<ShaderProgram>(shaders::kDepthVertex, shaders::kDepthFragment, "depth");
}

GlDevice::~GlDevice() {
  make_current();
  for (auto& p : mesh_program_) p.reset();
  for (auto& p : ground_program_) p.reset();
  sky_program_.reset();
  depth_program_.reset();
  fxaa_program_.reset();
  layer_copy_program_.reset();
  layer_resolve_program_.reset();
  shadow_map_.reset();
  if (t_current == this) t_current = nullptr;
}

void GlDevice::make_current() {
  if (t_current == this) return;
  context_->make_current();
  t_current = this;
}

void GlDevice::release() {
  if (t_current != this) return;
  context_->release();
  t_current = nullptr;
}

std::string GlDevice::description() {
  make_current();
  return context_->name();
}

// Every receiver gets the soft kernel (walls were stair-stepped with a single 2x2 PCF tap); it runs only
// where a shadow can fall (FrameRenderer's shadowed rectangles).
ShaderProgram& GlDevice::mesh_program(bool shadows, bool fog) {
  make_current();
  return lit_program(mesh_program_[2 * int(shadows) + int(fog)], shadows, fog, shaders::kMeshFragment, "mesh");
}

ShaderProgram& GlDevice::ground_program(bool shadows, bool fog) {
  make_current();
  return lit_program(ground_program_[2 * int(shadows) + int(fog)], shadows, fog, shaders::kGroundFragment, "ground");
}

namespace {

ShaderProgram& made_once(std::unique_ptr<ShaderProgram>& p, const char* vertex, const char* fragment, const char* name) {
  if (!p) p = std::make_unique<ShaderProgram>(vertex, fragment, name);
  return *p;
}

}  // namespace

ShaderProgram& GlDevice::fxaa_program() {
  make_current();
  return made_once(fxaa_program_, shaders::kSkyVertex, shaders::kFxaaFragment, "fxaa");
}

ShaderProgram& GlDevice::layer_copy_program() {
  make_current();
  return made_once(layer_copy_program_, shaders::kLayerVertex, shaders::kLayerCopyFragment, "layer copy");
}

ShaderProgram& GlDevice::layer_resolve_program() {
  make_current();
  return made_once(layer_resolve_program_, shaders::kLayerVertex, shaders::kLayerResolveFragment, "layer resolve");
}

ShadowMap& GlDevice::shadow_map() {
  if (!shadow_map_) {
    make_current();
    shadow_map_ = std::make_unique<ShadowMap>(kShadowMapSize_px);
  }
  return *shadow_map_;
}

}  // namespace rotorlab
