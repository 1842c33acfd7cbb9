#include "render/gl/gl_context.h"

#include <glad/gl.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render/settings/setting_names.h"

namespace rotorlab {

std::string backend_name(GlBackendKind kind) { return gl_backend_name(kind); }

ScopedRasterThreads::ScopedRasterThreads(int threads)
    : set_(threads >= 0 && std::getenv("LP_NUM_THREADS") == nullptr) {
  if (set_) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

ScopedRasterThreads::~ScopedRasterThreads() {
  if (set_) unsetenv("LP_NUM_THREADS");
}

std::unique_ptr<GlContext> create_gl_context(GlBackendKind kind, int cpu_raster_threads) {
  const std::string other = backend_name(kind == GlBackendKind::kEgl ? GlBackendKind::kOsmesa : GlBackendKind::kEgl);
  const ScopedRasterThreads threads(cpu_raster_threads);
  try {
    return kind == GlBackendKind::kEgl ? create_egl_context() : create_osmesa_context();
  } catch (const std::exception& e) {
    throw std::runtime_error("OpenGL backend '" + backend_name(kind) + "' could not start: " + e.what() +
                             " (try the other backend: --gl " + other + ")");
  }
}

GlInfo query_gl_info() {
  GlInfo info;
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  info.core_profile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  glGetIntegerv(GL_MAX_SAMPLES, &info.max_samples);
  info.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return info;
}

void load_gl_functions(GlProcLoader get_proc, const std::string& backend) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  if (version == 0) throw std::runtime_error(backend + ": loading the OpenGL functions failed");
  const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  if (major * 10 + minor < 33) {
    throw std::runtime_error(backend + ": got OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                             ", need 3.3 core");
  }
}

}  // namespace rotorlab
