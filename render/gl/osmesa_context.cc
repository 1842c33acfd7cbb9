// OSMesa backend: Mesa's off-screen context on the CPU (llvmpipe). The renderer draws into its own FBOs,
// so the OSMesa colour buffer is only a 1x1 placeholder that OSMesaMakeCurrent requires.
// glad first: it stands in for GL/gl.h, which osmesa.h would include otherwise.
#include <glad/gl.h>
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <cstdint>
#include <stdexcept>

#include "render/gl/gl_context.h"

namespace rotorlab {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE,    OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesaCreateContextAttribs gave no OpenGL 3.3 core context (needs Mesa's "
                               "gallium OSMesa with llvmpipe; check MESA_GL_VERSION_OVERRIDE and GALLIUM_DRIVER)");
    }
    make_current();
  }
  // Unbound first where it is current (this thread): destroying a current context leaves Mesa's
  // thread-local current-context pointer dangling until the next make-current.
  ~OsmesaContext() override {
    if (OSMesaGetCurrentContext() == context_) release();
    OSMesaDestroyContext(context_);
  }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, placeholder_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    load_gl_functions(reinterpret_cast<GlProcLoader>(&OSMesaGetProcAddress), "osmesa");
  }

  // No context and no buffer unbinds the current one: osmesa.h does not say so, but Mesa's gallium OSMesa
  // (src/gallium/frontends/osmesa/osmesa.c, the only OSMesa since Mesa 20) special-cases exactly that pair
  // (st_api_make_current(NULL, ...), GL_TRUE) before it checks the size, so the zero size is never read.
  // Called from destructors, so it cannot throw; that pair always succeeds.
  void release() override { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

  std::string name() const override {
    return std::string("osmesa (") + reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ")";
  }

 private:
  OSMesaContext context_ = nullptr;
  uint8_t placeholder_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace rotorlab
