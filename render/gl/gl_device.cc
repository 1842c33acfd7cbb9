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

}  // namespace

GlDevice::GlDevice(GlBackendKind backend, int cpu_raster_threads, const std::vector<std::string>& mesh_files)
    : context_(create_gl_context(backend, cpu_raster_threads)), mesh_files_(mesh_files), backend_(backend) {
  t_current = this;
  const std::string plain_lighting = std::string(shaders::kShadowsOff) + shaders::kLighting;
  ground_program_ = std::make_unique<ShaderProgram>(shaders::kMeshVertex,
                          std::string(shaders::kShadowsOn) + shaders::kLighting + shaders::kGroundFragment,
                          "ground");
  plain_ground_program_ = std::make_unique<ShaderProgram>(shaders::kMeshVertex, plain_lighting + shaders::kGroundFragment, "ground");
  sky_program_ = std::make_unique<ShaderProgram>(shaders::kSkyVertex, shaders::kSkyFragment, "sky");
  depth_program_ = std::make_unique<ShaderProgram>(shaders::kDepthVertex, shaders::kDepthFragment, "depth");
  bind_shadow_sampler(*ground_program_);
  bind_shadow_sampler(*plain_ground_program_);
}

GlDevice::~GlDevice() {
  make_current();
  for (auto& p : mesh_program_) p.reset();
  ground_program_.reset();
  plain_ground_program_.reset();
  sky_program_.reset();
  depth_program_.reset();
  fxaa_program_.reset();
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

ShaderProgram& GlDevice::mesh_program(bool shadows) {
  std::unique_ptr<ShaderProgram>& p = mesh_program_[shadows ? 1 : 0];
  if (!p) {
    make_current();
    // Every receiver gets the soft kernel (walls were stair-stepped with a single 2x2 PCF tap); it runs only
    // where a shadow can fall (FrameRenderer's shadowed rectangle).
    const std::string lighting = std::string(shadows ? shaders::kShadowsOn : shaders::kShadowsOff) + shaders::kLighting;
    p = std::make_unique<ShaderProgram>(shaders::kMeshVertex, lighting + shaders::kMeshFragment, "mesh");
    bind_shadow_sampler(*p);
  }
  return *p;
}

ShaderProgram& GlDevice::fxaa_program() {
  if (!fxaa_program_) {
    make_current();
    fxaa_program_ = std::make_unique<ShaderProgram>(shaders::kSkyVertex, shaders::kFxaaFragment, "fxaa");
  }
  return *fxaa_program_;
}

ShadowMap& GlDevice::shadow_map() {
  if (!shadow_map_) {
    make_current();
    shadow_map_ = std::make_unique<ShadowMap>(kShadowMapSize_px);
  }
  return *shadow_map_;
}

}  // namespace rotorlab
