// When a backend cannot give OpenGL 3.3 core, the error names the backend, the reason and the other backend.
// Mesa is made to offer at most OpenGL 3.1 (MESA_GL_VERSION_OVERRIDE), in its own test binary, so that no
// other test runs under the override.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "render/gl/gl_context.h"

namespace rotorlab {
namespace {

void expect_clear_failure(GlBackendKind kind, const std::string& other) {
  try {
    create_gl_context(kind);
    FAIL() << backend_name(kind) << " started despite the override";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'" + backend_name(kind) + "' could not start"), std::string::npos) << message;
    EXPECT_NE(message.find("3.3 core"), std::string::npos) << message;
    EXPECT_NE(message.find("--gl " + other), std::string::npos) << message;
  }
}

TEST(GlContextFailure, BothBackendsSayWhyAndSuggestTheOther) {
  ASSERT_EQ(setenv("MESA_GL_VERSION_OVERRIDE", "3.1", 1), 0);
  expect_clear_failure(GlBackendKind::kOsmesa, "egl");
  expect_clear_failure(GlBackendKind::kEgl, "osmesa");
  unsetenv("MESA_GL_VERSION_OVERRIDE");
}

}  // namespace
}  // namespace rotorlab
