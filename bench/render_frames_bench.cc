// Frames per second of FrameRenderer (3D view only, no encoding) for the demo flight:
// 1280x720 in each anti-aliasing mode (--aa), with and without shadows, on each GL backend. Optional:
// --png DIR writes a few frames; --aa MODE measures that mode only.
//   build/bench/bench_render_frames_bench [--frames N] [--png DIR] [--only osmesa|egl] [--size WxH]
//                                         [--trajectory CSV] [--aa MODE]  (quad_x airframe, auto camera)
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "render/gl/frame_renderer.h"
#include "render/gl/gl_context.h"
#include "render/image/png_io.h"
#include "render/settings/render_overrides.h"
#include "render/view/camera.h"
#include "render/view/demo_flight.h"

using namespace rotorlab;

namespace {

// CPU time of the whole process (llvmpipe's rasteriser threads included): meaningful on a busy machine.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string g_trajectory_csv;  // --trajectory: a real flight instead of the demo one

double run(GlBackendKind backend, const std::string& aa, bool shadows, int frames, const std::string& png_dir, int w,
           int h) {
  RenderSettings settings;
  settings.backend = backend;
  set_aa_mode(settings, aa);
  settings.shadows = shadows;
  const TrajectorySampler trajectory(
      g_trajectory_csv.empty() ? demo_flight_table({}) : TrajectoryTable::read_csv(g_trajectory_csv), "flight");
  const Airframe airframe = demo_airframe("quad_x");
  CameraSettings cam;
  const CameraRig rig(cam, trajectory);
  FrameRenderer renderer(settings, airframe, trajectory);
  Image image;
  renderer.render(0.0, rig.at(0.0), w, h, image);  // warm-up (shader compile, buffers)
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  for (int f = 0; f < frames; ++f) {
    const double t = trajectory.end_s() * f / frames;
    renderer.render(t, rig.at(t), w, h, image);
    if (!png_dir.empty() && f % (frames / 4 > 0 ? frames / 4 : 1) == 0) {
      write_png(png_dir + "/bench_" + backend_name(backend) + "_" + std::to_string(f) + ".png", image);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu_ms = 1e3 * (cpu_seconds() - cpu_start) / frames;
  std::printf("%-7s %4dx%-4d aa %-17s shadows %-3s  %6.1f frames/s  %6.1f ms CPU/frame (all threads)  (%s)\n",
              backend_name(backend).c_str(), w, h, aa.c_str(), shadows ? "on" : "off", frames / s, cpu_ms,
              renderer.backend_description().c_str());
  return frames / s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60, w = 1280, h = 720;
  std::string png_dir, only, aa;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--png")) png_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--aa")) aa = argv[i + 1];
    if (!std::strcmp(argv[i], "--trajectory")) g_trajectory_csv = argv[i + 1];
    if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &w, &h);
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("LP_NUM_THREADS=%s\n", threads ? threads : "(default)");
  for (GlBackendKind b : {GlBackendKind::kOsmesa, GlBackendKind::kEgl}) {
    if (!only.empty() && only != backend_name(b)) continue;
    try {
      bool first = true;
      for (const char* mode : {"msaa4", "msaa4-whole-frame", "fxaa", "none"}) {
        if (!aa.empty() && aa != mode) continue;
        for (bool shadows : {true, false}) run(b, mode, shadows, frames, std::exchange(first, false) ? png_dir : "", w, h);
      }
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", backend_name(b).c_str(), e.what());
    }
  }
  return 0;
}
