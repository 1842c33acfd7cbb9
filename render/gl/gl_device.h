#pragma once
// GlDevice: what every view of a render shares, made once and passed in (Filament's Engine): the GL
// context, the compiled shader programs, the shadow map and a cache of the mesh files read so far.
// Views (FrameRenderer) keep only what is their own: the run's geometry, instances and render targets.
// One thread at a time: release() it on one thread before another uses it (EGL refuses a context that
// is current elsewhere). Every use makes it current on the calling thread first.
#include <memory>
#include <string>
#include <vector>

#include "render/gl/gl_context.h"
#include "render/mesh/mesh.h"
#include "render/mesh/mesh_file_cache.h"

namespace rotorlab {

// GL types stay out of this header (it reaches the app and tests, which do not see glad).
class ShaderProgram;
class ShadowMap;

constexpr int kShadowMapSize_px = 1024;

class GlDevice {
 public:
  // Creates the context of `backend` (throws std::runtime_error naming it, see create_gl_context, which
  // also says what `cpu_raster_threads` does) and compiles the shaders; the context is current on the
  // calling thread afterwards. `mesh_files` are read meanwhile (from the context on), on a thread of their
  // own (MeshFileCache).
  explicit GlDevice(GlBackendKind backend, int cpu_raster_threads = -1, const std::vector<std::string>& mesh_files = {});
  ~GlDevice();
  GlDevice(const GlDevice&) = delete;
  GlDevice& operator=(const GlDevice&) = delete;

  void make_current();  // cheap when it already is current on this thread
  void release();       // no longer current on this thread
  GlBackendKind backend() const { return backend_; }
  std::string description();  // "osmesa (llvmpipe ...)"

  // Lit meshes and the ground plane, with or without the shadow lookup and the fog; made on first use.
  ShaderProgram& mesh_program(bool shadows, bool fog);
  ShaderProgram& ground_program(bool shadows, bool fog);
  ShaderProgram& sky_program() { return *sky_program_; }
  ShaderProgram& depth_program() { return *depth_program_; }
  ShaderProgram& fxaa_program();  // the post-process anti-aliasing pass; compiled on first use
  // A multisampled layer's copy in and resolve (FrameTargets); compiled on first use.
  ShaderProgram& layer_copy_program();
  ShaderProgram& layer_resolve_program();
  ShadowMap& shadow_map();  // made on first use; a view renders its own shadows into it each frame

  // The contents of a mesh file, read once per device (assimp's parsing is the slow part of a new view).
  // Throws InputError naming the file, as load_mesh does.
  const MeshData& mesh_file(const std::string& path) { return mesh_files_.get(path); }

 private:
  std::unique_ptr<GlContext> context_;  // first member: destroyed last, after every GL object
  // Starts reading once the context is made: create_gl_context may set LP_NUM_THREADS, and no other thread
  // may run while the environment changes.
  MeshFileCache mesh_files_;
  GlBackendKind backend_;
  std::unique_ptr<ShaderProgram> mesh_program_[4], ground_program_[4], sky_program_, depth_program_, fxaa_program_,
      layer_copy_program_, layer_resolve_program_;
  std::unique_ptr<ShadowMap> shadow_map_;
};

}  // namespace rotorlab
