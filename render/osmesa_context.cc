// OSMesa backend: Mesa's off-screen context on the CPU (llvmpipe). The renderer draws into its own FBOs,
// so the OSMesa colour buffer is only a 1x1 placeholder that OSMesaMakeCurrent requires.
// glad first: it stands in for GL/gl.h, which osmesa.h would include otherwise.
#include <glad/gl.h>
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <cstdint>
#include <stdexcept>

#include "render/gl_context.h"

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
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, placeholder_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    load_gl_functions(reinterpret_cast<GlProcLoader>(&OSMesaGetProcAddress), "osmesa");
  }

  // OSMesaMakeCurrent with no context unbinds the current one (Mesa's documented special case).
  void release() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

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
