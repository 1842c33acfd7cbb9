// HUD cost per frame at 720p and 1080p (microseconds), and sample PNGs to look at:
//   build/bench/bench_hud_bench [OUT_DIR]   writes OUT_DIR/hud_{320x180,1280x720,1920x1080}.png when given.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <string>

#include "render/image/png_io.h"
#include "render/overlay/hud_overlay.h"

using namespace rotorlab;

namespace {

TrajectorySampler flight() {
  TrajectoryTable table({"t", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"});
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 100.0;
    table.append({t, t, 0.0, 1.0 + 0.15 * t, 1.0, 0.0, 0.15, 1.0, 0.0, 0.0, 0.0});
  }
  return TrajectorySampler(std::move(table), "bench.csv");
}

Image backdrop(int w, int h) {  // sky gradient over a green ground, like a rendered frame
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      const bool ground = y > h * 6 / 10;
      p[0] = static_cast<uint8_t>(ground ? 90 : 150 + 80 * y / h);
      p[1] = static_cast<uint8_t>(ground ? 130 : 190 + 50 * y / h);
      p[2] = static_cast<uint8_t>(ground ? 80 : 250);
      p[3] = 255;
    }
  }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  const TrajectorySampler traj = flight();
  const HudOverlay hud(traj, "Lab 2: waypoint flight");
  for (const auto& [w, h] : {std::pair<int, int>{320, 180}, {1280, 720}, {1920, 1080}}) {
    Image frame = backdrop(w, h);
    hud.draw(0.0, frame);  // builds the layout and glyph caches once
    const int frames = 2000;
    // CPU time as well as wall time: the machine is shared, and wall time counts other processes.
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < frames; ++i) hud.draw(i / 30.0 * 0.15, frame);
    const double cpu_us = 1e6 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / frames;
    const double wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / frames;
    std::printf("HUD %dx%d: %.1f us CPU per frame (%.1f us wall)\n", w, h, cpu_us, wall_us);
    if (argc > 1) {
      Image sample = backdrop(w, h);
      hud.draw(6.4, sample);
      write_png(std::string(argv[1]) + "/hud_" + std::to_string(w) + "x" + std::to_string(h) + ".png", sample);
    }
  }
  return 0;
}
