// Both GL backends give an OpenGL 3.3+ core context with multisampling on this machine's Mesa.
#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include "render/gl_context.h"

namespace rotorlab {
namespace {

void expect_core_33(GlBackendKind kind) {
  const auto context = create_gl_context(kind);
  const GlInfo info = query_gl_info();
  EXPECT_GE(info.major * 10 + info.minor, 33) << info.renderer;
  EXPECT_TRUE(info.core_profile) << info.renderer;
  EXPECT_GE(info.max_samples, 4) << "MSAA 4x needs GL_MAX_SAMPLES >= 4";
  EXPECT_EQ(context->name().rfind(backend_name(kind), 0), 0u) << context->name();
}

TEST(GlContext, OsmesaGivesCoreProfile33) { expect_core_33(GlBackendKind::kOsmesa); }
TEST(GlContext, EglSurfacelessGivesCoreProfile33) { expect_core_33(GlBackendKind::kEgl); }

TEST(GlContext, ContextsCanBeCreatedOneAfterTheOtherOnOneThread) {
  for (int i = 0; i < 2; ++i) {
    auto a = create_gl_context(GlBackendKind::kOsmesa);
    auto b = create_gl_context(GlBackendKind::kEgl);
    a->make_current();
    EXPECT_GE(query_gl_info().major, 3);
  }
}

TEST(GlContext, TwoEglContextsAliveTogetherBothKeepWorking) {
  auto a = create_gl_context(GlBackendKind::kEgl);
  {
    auto b = create_gl_context(GlBackendKind::kEgl);
    EXPECT_GE(query_gl_info().major, 3);
  }  // b gone: a's display must still be usable
  a->make_current();
  EXPECT_GE(query_gl_info().major * 10 + query_gl_info().minor, 33);
}

// A context is unbound before it is destroyed (the sanitizer build once saw it destroyed while current),
// so nothing on this thread still points at it afterwards.
TEST(GlContext, ADestroyedContextIsNoLongerCurrent) {
  {
    auto a = create_gl_context(GlBackendKind::kOsmesa);
    ASSERT_NE(OSMesaGetCurrentContext(), nullptr);
  }
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  {
    auto b = create_gl_context(GlBackendKind::kEgl);
    ASSERT_NE(eglGetCurrentContext(), EGL_NO_CONTEXT);
  }
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

}  // namespace
}  // namespace rotorlab
