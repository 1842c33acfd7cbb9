#pragma once
// GlContext: an off-screen OpenGL 3.3 core context, current on the thread that created it.
// One small file per backend (osmesa_context.cc, egl_context.cc) keeps the windowing-system code away
// from the renderer, which draws into its own framebuffer objects and never touches a window surface.
#include <memory>
#include <string>

#include "render/settings/render_settings.h"

namespace rotorlab {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread and (re)loads the GL function pointers for it.
  virtual void make_current() = 0;
  // Makes no context current on the calling thread, so that another thread may take this one.
  virtual void release() = 0;
  // "osmesa" or "egl", plus the GL_RENDERER string once current (for messages and benchmarks).
  virtual std::string name() const = 0;
};

// Creates and makes current the context of `kind`. Throws std::runtime_error naming the backend,
// the reason, and the other backend to try. `cpu_raster_threads` (>= 0) asks Mesa's llvmpipe (OSMesa, and
// EGL without a GPU) for that many rasteriser threads, 0 for none (the calling thread rasterises): llvmpipe
// reads LP_NUM_THREADS once per process, when the first context is made, so only the process's first
// context can choose; a value the user set in the environment wins. -1: Mesa's default (one per core).
std::unique_ptr<GlContext> create_gl_context(GlBackendKind kind, int cpu_raster_threads = -1);

// LP_NUM_THREADS set to `threads` (>= 0) for this object's lifetime, unless the user set it, and taken out
// again after: llvmpipe reads it when a context is made, and child processes (rotorlab batch's) must not
// inherit a choice made for one render. -1 leaves the environment alone.
class ScopedRasterThreads {
 public:
  explicit ScopedRasterThreads(int threads);
  ~ScopedRasterThreads();
  ScopedRasterThreads(const ScopedRasterThreads&) = delete;
  ScopedRasterThreads& operator=(const ScopedRasterThreads&) = delete;

 private:
  bool set_;
};

// Backend factories (each in its own file). Throw std::runtime_error with the reason.
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

// "osmesa" / "egl".
std::string backend_name(GlBackendKind kind);

// What the current context is (for tests, benchmarks and messages).
struct GlInfo {
  int major = 0, minor = 0;
  bool core_profile = false;
  int max_samples = 0;
  std::string renderer;
};
GlInfo query_gl_info();

// Loads the GL 3.3 core entry points through `get_proc` (glad) and checks the version; throws
// std::runtime_error naming `backend` if the context is older than 3.3 or not core.
using GlProcLoader = void (*(*)(const char*))();
void load_gl_functions(GlProcLoader get_proc, const std::string& backend);

}  // namespace rotorlab
