#pragma once
// ProgressBar: one self-overwriting line on stderr while a render runs: bar, frames done/total,
// frames per second and time left. Drawn only when stderr is a terminal (never into logs or pipes)
// and not --quiet; redrawn at most ~10 times a second so it costs nothing next to rendering.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rotorlab {

// "[##########..........]  150/300 frames  42.0 fps  3.6 s left" (pure, for tests).
std::string format_progress(int64_t done, int64_t total, double elapsed_s, int bar_width = 24);

bool stderr_is_terminal();

class ProgressBar {
 public:
  // `out` = nullptr disables the bar (quiet, or not a terminal).
  ProgressBar(int64_t total_frames, std::FILE* out);
  ~ProgressBar();  // ends the line if anything was drawn
  void update(int64_t frames_done);
  void finish();   // final state and a newline

 private:
  void draw(int64_t frames_done);
  int64_t total_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace rotorlab
