// Both GL backends give an OpenGL 3.3+ core context with multisampling on this machine's Mesa.
#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include "render/gl_context.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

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

// Threads of this process named llvmpipe-N: Mesa's rasteriser threads.
int llvmpipe_threads() {
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    n += name.rfind("llvmpipe-", 0) == 0;
  }
  return n;
}

// Each check in a process of its own (re-run, not forked: llvmpipe sets itself up once per process, at
// its first context): asked for no rasteriser thread the process has none, by default one per core, and
// a user's LP_NUM_THREADS wins. The variable is taken out again (rotorlab batch's children must not
// inherit a choice made for one render).
void expect_threads(const char* user_value, int asked, int expected) {
  EXPECT_EXIT(
      {
        if (user_value) setenv("LP_NUM_THREADS", user_value, 1);
        else unsetenv("LP_NUM_THREADS");
        const auto context = create_gl_context(GlBackendKind::kOsmesa, asked);
        const char* after = std::getenv("LP_NUM_THREADS");
        const bool env_kept = user_value ? after && std::string(after) == user_value : after == nullptr;
        std::exit(llvmpipe_threads() == expected && env_kept ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "")
      << "LP_NUM_THREADS " << (user_value ? user_value : "unset") << ", asked " << asked << ", expected " << expected;
}

TEST(GlContextDeathTest, RasteriserThreadsAsAskedUnlessTheUserSetThem) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  expect_threads(nullptr, 0, 0);
  expect_threads(nullptr, -1, cores > 1 ? std::min(cores, 16) : 0);  // Mesa's default, LP_MAX_THREADS 16
  expect_threads("1", 0, 1);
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
