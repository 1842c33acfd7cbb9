// Scope panels speed: ms per 1280x720 frame for drawing the panels (what they add to each rendered frame),
// for 1, 2 and 3 panels on the right and 3 at the bottom, after the one-off PLplot pre-render.
//   bench_panels_bench [SCENE.yaml] [FRAME.png]   (default scene: scenes/default.yaml; FRAME.png: a sample frame)
#include <chrono>
#include <cstdio>
#include <string>

#include "plot/scope_panels.h"
#include "render/png_io.h"
#include "sim/scene.h"
#include "sim/simulator.h"

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rotorlab;
  const std::string scene_path = argc > 1 ? argv[1] : "scenes/default.yaml";
  const Scene scene = load_scene(scene_path);
  const TrajectorySampler sampler(simulate(scene).trajectory, scene_path);
  struct Case {
    const char* name;
    PanelLayout layout;
  };
  PanelLayout one, two, three, bottom;
  one.groups = {"position"};
  two.groups = {"position", "attitude"};
  bottom.side = PanelLayout::Side::kBottom;
  bottom.fraction = 0.3;
  const Case cases[] = {{"right, 1 panel ", one}, {"right, 2 panels", two}, {"right, 3 panels", three},
                        {"bottom, 3 panels", bottom}};
  const int w = 1280, h = 720, frames = 600;
  std::printf("scope panels on %dx%d frames, %zu trajectory rows, %d frames per case\n", w, h,
              sampler.table().rows(), frames);
  for (const Case& c : cases) {
    const ScopePanels panels(c.layout, sampler.table(), "bench");
    auto t0 = std::chrono::steady_clock::now();
    panels.prepare(w, h);
    const double prepare_ms = ms_since(t0);
    Image frame(w, h);
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      const double t = sampler.start_s() + (sampler.end_s() - sampler.start_s()) * i / (frames - 1);
      panels.draw(t, frame);
    }
    const double per_frame = ms_since(t0) / frames;
    std::printf("%s: %.3f ms per frame (%.0f frames/s alone), one-off PLplot pre-render %.1f ms\n", c.name,
                per_frame, 1000.0 / per_frame, prepare_ms);
    if (argc > 2 && &c == &cases[2]) {
      for (size_t i = 0; i < frame.rgba.size(); i += 4) {  // grey where the 3D view would be
        if (frame.rgba[i + 3] == 0) frame.rgba[i] = frame.rgba[i + 1] = frame.rgba[i + 2] = 90, frame.rgba[i + 3] = 255;
      }
      panels.draw(sampler.start_s() + 0.55 * (sampler.end_s() - sampler.start_s()), frame);
      write_png(argv[2], frame);
    }
  }
  std::printf("budget: 25 %% of a 100 frames/s renderer = 2.5 ms per frame\n");
  return 0;
}
