#include "render/pipeline/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace rotorlab {

std::string format_progress(int64_t done, int64_t total, double elapsed_s, int bar_width) {
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * bar_width + 1e-9);
  std::string bar = "[" + std::string(static_cast<size_t>(filled), '#') +
                    std::string(static_cast<size_t>(bar_width - filled), '.') + "]";
  const double fps = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  char text[128];
  if (fps > 0) {
    const double left_s = static_cast<double>(total - done) / fps;
    std::snprintf(text, sizeof(text), "  %lld/%lld frames  %.1f fps  %.1f s left", static_cast<long long>(done),
                  static_cast<long long>(total), fps, left_s);
  } else {
    std::snprintf(text, sizeof(text), "  %lld/%lld frames", static_cast<long long>(done), static_cast<long long>(total));
  }
  return bar + text;
}

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(int64_t total_frames, std::FILE* out)
    : total_(total_frames), out_(out), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (drawn_ && out_) std::fputc('\n', out_);
}

void ProgressBar::update(int64_t frames_done) {
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(frames_done);
}

void ProgressBar::finish() {
  if (!out_) return;
  draw(total_);
  std::fputc('\n', out_);
  drawn_ = false;
}

void ProgressBar::draw(int64_t frames_done) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // \r returns to the line start; \033[K clears what a longer previous line left behind.
  std::fprintf(out_, "\r%s\033[K", format_progress(frames_done, total_, elapsed_s).c_str());
  std::fflush(out_);
  drawn_ = true;
}

}  // namespace rotorlab
