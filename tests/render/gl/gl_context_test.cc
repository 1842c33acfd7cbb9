// Both GL backends give an OpenGL 3.3+ core context with multisampling on this machine's Mesa.
#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include "render/gl/gl_context.h"

#include <cstdlib>
#include <string>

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

// What llvmpipe is told: LP_NUM_THREADS while the context is made. Counting Mesa's threads instead would
// test the driver (its threads name themselves some time after they start, so a count races).
std::string lp_num_threads() {
  const char* value = std::getenv("LP_NUM_THREADS");
  return value ? value : "unset";
}

TEST(ScopedRasterThreads, SetsTheAskedCountWhileAliveAndTakesItOutAfter) {
  unsetenv("LP_NUM_THREADS");
  {
    const ScopedRasterThreads none(0);
    EXPECT_EQ(lp_num_threads(), "0");
  }
  EXPECT_EQ(lp_num_threads(), "unset");
  {
    const ScopedRasterThreads three(3);
    EXPECT_EQ(lp_num_threads(), "3");
  }
  EXPECT_EQ(lp_num_threads(), "unset");
}

TEST(ScopedRasterThreads, MesasDefaultLeavesTheEnvironmentAlone) {
  unsetenv("LP_NUM_THREADS");
  {
    const ScopedRasterThreads mesa_default(-1);
    EXPECT_EQ(lp_num_threads(), "unset");
  }
  EXPECT_EQ(lp_num_threads(), "unset");
}

TEST(ScopedRasterThreads, TheUsersValueWinsAndStays) {
  setenv("LP_NUM_THREADS", "1", 1);
  {
    const ScopedRasterThreads none(0);
    EXPECT_EQ(lp_num_threads(), "1");
  }
  EXPECT_EQ(lp_num_threads(), "1");
  unsetenv("LP_NUM_THREADS");
}

// The context is made under the choice and the environment is as before once it exists (each check in a
// process of its own: llvmpipe sets itself up once per process, at its first context).
void expect_environment_kept(const char* user_value, int asked) {
  EXPECT_EXIT(
      {
        if (user_value) setenv("LP_NUM_THREADS", user_value, 1);
        else unsetenv("LP_NUM_THREADS");
        const auto context = create_gl_context(GlBackendKind::kOsmesa, asked);
        const bool kept = lp_num_threads() == (user_value ? user_value : "unset");
        std::exit(kept && query_gl_info().major >= 3 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "")
      << "LP_NUM_THREADS " << (user_value ? user_value : "unset") << ", asked " << asked;
}

TEST(GlContextDeathTest, RasteriserThreadsAsAskedUnlessTheUserSetThem) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  expect_environment_kept(nullptr, 0);
  expect_environment_kept(nullptr, -1);
  expect_environment_kept("1", 0);
}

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
