// Scope panels speed on 1280x720 frames.
//  1. Panels alone: ms per frame for drawing 1-3 panels (what they add to each frame), after the one-off
//     PLplot pre-render, for a simulated scene (default scenes/default.yaml).
//  2. With the renderer (unless --no-render): frames/s of FrameRenderer's 720p 3D view alone, and of the
//     3D view in the panels' view_rect + copy into the frame + 3 panels, on the demo flight.
//   build/bench/bench_panels_bench [--scene SCENE.yaml] [--frames N] [--png FRAME.png] [--no-render]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "plot/plot_groups.h"
#include "plot/scope_panels.h"
#include "render/gl/frame_renderer.h"
#include "render/image/png_io.h"
#include "render/view/camera.h"
#include "render/view/demo_flight.h"
#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"

using namespace rotorlab;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void panels_alone(const TrajectorySampler& sampler, int frames, const std::string& png) {
  PanelLayout one, two, three, bottom;
  one.groups = {"position"};
  two.groups = {"position", "attitude"};
  bottom.side = PanelLayout::Side::kBottom;
  bottom.fraction = 0.3;
  const std::pair<const char*, PanelLayout> cases[] = {
      {"right, 1 panel  ", one}, {"right, 2 panels ", two}, {"right, 3 panels ", three}, {"bottom, 3 panels", bottom}};
  const int w = 1280, h = 720;
  std::printf("panels alone, %dx%d, %zu trajectory rows, %d frames per case\n", w, h, sampler.table().rows(), frames);
  for (const auto& [name, layout] : cases) {
    const ScopePanels panels(layout, sampler.table(), "bench");
    auto t0 = Clock::now();
    panels.prepare(w, h);
    const double prepare_ms = ms_since(t0);
    Image frame(w, h);
    t0 = Clock::now();
    for (int i = 0; i < frames; ++i) {
      panels.draw(sampler.start_s() + (sampler.end_s() - sampler.start_s()) * i / (frames - 1), frame);
    }
    const double per_frame = ms_since(t0) / frames;
    std::printf("  %s: %.3f ms per frame, one-off PLplot pre-render %.0f ms\n", name, per_frame, prepare_ms);
    if (!png.empty() && &layout == &cases[2].second) {
      for (size_t i = 0; i < frame.rgba.size(); i += 4) {  // grey where the 3D view would be
        if (frame.rgba[i + 3] == 0) frame.rgba[i] = frame.rgba[i + 1] = frame.rgba[i + 2] = 90, frame.rgba[i + 3] = 255;
      }
      panels.draw(sampler.start_s() + 0.55 * (sampler.end_s() - sampler.start_s()), frame);
      write_png(png, frame);
    }
  }
}

void with_renderer(int frames) {
  const int w = 1280, h = 720;
  const TrajectorySampler trajectory(demo_flight_table({}), "demo");
  const Airframe airframe = demo_airframe("quad_x");
  const CameraRig rig(CameraSettings{}, trajectory);
  FrameRenderer renderer(RenderSettings{}, airframe, trajectory);
  PanelLayout layout;  // the first three groups the demo flight has columns for
  layout.groups.clear();
  for (const std::string& g : scope_group_names()) {
    if (layout.groups.size() < 3 && build_scope_group(g, trajectory.table(), {}).data) layout.groups.push_back(g);
  }
  const ScopePanels panels(layout, trajectory.table(), "bench");
  panels.prepare(w, h);
  const PixelRect view = panels.view_rect(w, h);
  Image frame(w, h), view_image;
  renderer.render(0.0, rig.at(0.0), w, h, view_image);  // warm-up (shaders, buffers)
  for (bool with_panels : {false, true}) {
    const auto t0 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      const double t = trajectory.end_s() * f / frames;
      if (!with_panels) {
        renderer.render(t, rig.at(t), w, h, frame);
        continue;
      }
      renderer.render(t, rig.at(t), view.width, view.height, view_image);
      for (int y = 0; y < view.height; ++y) {
        std::memcpy(frame.pixel(view.x, view.y + y), view_image.pixel(0, y), static_cast<size_t>(view.width) * 4);
      }
      panels.draw(t, frame);
    }
    const double ms = ms_since(t0) / frames;
    const int view_w = with_panels ? view.width : w, view_h = with_panels ? view.height : h;
    std::printf("  3D view %dx%d %s: %.1f ms per frame, %.1f frames/s\n", view_w, view_h,
                with_panels ? "+ 3 panels" : "alone     ", ms, 1000.0 / ms);
  }
  std::printf("  (%s; the panels draw into the width the 3D view gives up)\n", renderer.backend_description().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path = "scenes/default.yaml", png;
  int frames = 60;
  bool render = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-render") render = false;
    if (i + 1 >= argc) continue;
    if (a == "--scene") scene_path = argv[i + 1];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    if (a == "--png") png = argv[i + 1];
  }
  const Scene scene = load_scene(scene_path);
  const TrajectorySampler sampler(simulate(scene).trajectory, scene_path);
  panels_alone(sampler, 10 * frames, png);
  std::printf("budget: 25 %% of a 100 frames/s 720p renderer = 2.5 ms per frame\n");
  if (!render) return 0;
  std::printf("renderer (default settings), %d frames each\n", frames);
  try {
    with_renderer(frames);
  } catch (const std::exception& e) {
    std::printf("  renderer unavailable: %s\n", e.what());
  }
  return 0;
}
