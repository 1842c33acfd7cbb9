// EGL backend: a surfaceless context (EGL_MESA_platform_surfaceless: llvmpipe here, the GPU's driver
// where there is one), falling back to the first EGL device (EGL_EXT_platform_device, e.g. NVIDIA).
// No pbuffer or window: the renderer draws into its own FBOs (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/gl/gl_context.h"

namespace rotorlab {
namespace {

bool has_extension(EGLDisplay display, const char* name) {
  const char* list = eglQueryString(display, EGL_EXTENSIONS);
  return list != nullptr && std::string(" ") .append(list).append(" ").find(std::string(" ") + name + " ") !=
                                std::string::npos;
}

EGLDisplay open_display() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) throw std::runtime_error("eglGetPlatformDisplayEXT is missing");
  if (has_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLDeviceEXT devices[8];
  EGLint count = 0;
  if (query_devices != nullptr && query_devices(8, devices, &count) && count > 0) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  throw std::runtime_error("no surfaceless or device EGL display could be initialised");
}

class EglContext final : public GlContext {
 public:
  EglContext() : display_(open_display()) {
    if (!has_extension(display_, "EGL_KHR_surfaceless_context")) {
      fail("the display lacks EGL_KHR_surfaceless_context");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    const bool have_config = eglChooseConfig(display_, config_attribs, &config, 1, &configs) && configs > 0;
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    // EGL_KHR_no_config_context lets a surfaceless context go without a config.
    context_ = eglCreateContext(display_, have_config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                                context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 3.3 core) failed");
    make_current();
  }
  // The display is not terminated: every context of this platform shares the one EGLDisplay, and
  // eglTerminate would pull it from under another renderer still alive in the process.
  // Unbound first where it is current (this thread), so eglDestroyContext frees it now rather than at the
  // next make-current; a context current on no thread is only destroyed, leaving other threads' bindings.
  ~EglContext() override {
    if (context_ == EGL_NO_CONTEXT) return;
    if (eglGetCurrentContext() == context_) release();
    eglDestroyContext(display_, context_);
  }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent failed");
    load_gl_functions(reinterpret_cast<GlProcLoader>(&eglGetProcAddress), "egl");
  }

  void release() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

  std::string name() const override {
    return std::string("egl (") + reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ")";
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    const EGLint error = eglGetError();
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    throw std::runtime_error(why + " (EGL error 0x" + to_hex(error) + ")");
  }
  static std::string to_hex(EGLint v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(v));
    return buf;
  }

  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace rotorlab
