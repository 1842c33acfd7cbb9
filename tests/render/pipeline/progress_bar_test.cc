#include "render/pipeline/progress_bar.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace rotorlab {
namespace {

TEST(ProgressBar, FormatsFramesRateAndTimeLeft) {
  // 150 of 300 frames in 3 s: 50 fps, 150 frames left -> 3 s.
  EXPECT_EQ(format_progress(150, 300, 3.0, 10), "[#####.....]  150/300 frames  50.0 fps  3.0 s left");
  EXPECT_EQ(format_progress(0, 300, 0.0, 4), "[....]  0/300 frames");
  EXPECT_EQ(format_progress(300, 300, 2.0, 4), "[####]  300/300 frames  150.0 fps  0.0 s left");
}

// Everything written to stderr by `body`, through a temporary file standing in for fd 2.
template <typename Body>
std::string captured_stderr(Body body) {
  std::fflush(stderr);
  std::FILE* capture = std::tmpfile();
  const int saved = dup(STDERR_FILENO);
  dup2(fileno(capture), STDERR_FILENO);
  body();
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  std::string text(4096, '\0');
  std::rewind(capture);
  text.resize(std::fread(text.data(), 1, text.size(), capture));
  std::fclose(capture);
  return text;
}

TEST(ProgressBar, DisabledBarWritesNothing) {
  // A disabled bar has no stream; it must not fall back to stderr (which is where the bar would go).
  const std::string written = captured_stderr([] {
    ProgressBar bar(10, nullptr);
    bar.update(5);
    bar.finish();
  });
  EXPECT_EQ(written, "");
  // The capture itself works: the same calls with the bar on stderr leave its line there.
  const std::string enabled = captured_stderr([] {
    ProgressBar bar(10, stderr);
    bar.update(5);
    bar.finish();
  });
  EXPECT_NE(enabled.find("10/10 frames"), std::string::npos) << enabled;
}

TEST(ProgressBar, DrawsOnOneLineAndEndsWithNewline) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(4, f);
    for (int i = 1; i <= 4; ++i) bar.update(i);  // rate limited: only the first update draws
    bar.finish();
  }
  std::rewind(f);
  std::string text(256, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), f));
  std::fclose(f);
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_NE(text.find("4/4 frames"), std::string::npos);
}

}  // namespace
}  // namespace rotorlab
