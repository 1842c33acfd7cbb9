// End-to-end recorder benchmark: a scene (default: the default scene) simulated, rendered with the scene's
// own render section (the default scene: follow camera, lecture quality: MSAA 4x, shadows, HUD; 1280x720,
// 30 fps, H.264 CRF 22 superfast) and no scope panels, through the same render pipeline as `rotorlab run
// --panels none`. Prints seconds, frames/s and peak memory (RSS), then each stage alone, one after the other
// in one thread on the same frames, in CPU ms per frame: the shadow map, the 3D view, the AA resolve, the
// read-back (FrameRenderer::measure_stages), the HUD, RGBA->YUV and x264; then x264 alone on synthetic frames.
// --modes: the same for every camera mode (fixed, follow, chase, orbit, auto) at every --quality preset,
// one line each (end to end and per stage), the scene's own settings first. Any render flag is taken
// (--aa MODE, --no-shadows, --quality Q, --preset P, --camera M).
// Run from the project root:
//   build/bench/bench_render_bench [--modes] [--gl osmesa|egl] [--seconds S] [--width W --height H] [--scene F]
//                                  [--out DIR] [--stages 0] [render flags]
// Peak memory for a long render: bench_render_bench --seconds 600 --width 1920 --height 1080 (flat by design).
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/render_setup.h"
#include "render/gl/frame_renderer.h"
#include "render/gl/gl_device.h"
#include "render/overlay/hud_overlay.h"
#include "render/pipeline/render_pipeline.h"
#include "render/settings/render_overrides.h"
#include "render/settings/setting_names.h"
#include "render/video/rgba_to_yuv.h"
#include "render/video/video_encoder.h"
#include "render/view/airframe_model.h"
#include "render/view/camera.h"
#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"

using namespace rotorlab;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpu_s() {  // the whole process, every thread (llvmpipe's, x264's)
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage usage = {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

std::string arg(const std::vector<std::string>& args, const std::string& flag, const std::string& fallback) {
  for (size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == flag) return args[i + 1];
  }
  return fallback;
}

struct Flight {
  Scene scene;
  std::unique_ptr<TrajectorySampler> trajectory;
  double simulate_cpu_s = 0.0, simulate_wall_s = 0.0;
};

Flight fly(const std::vector<std::string>& args, double seconds) {
  Flight f{load_scene(arg(args, "--scene", "scenes/default.yaml")), nullptr};
  f.scene.simulation.duration_s = seconds;
  const double t0 = now_s(), c0 = cpu_s();
  SimulationResult sim = simulate(f.scene);
  f.simulate_cpu_s = cpu_s() - c0;
  f.simulate_wall_s = now_s() - t0;
  f.trajectory = std::make_unique<TrajectorySampler>(std::move(sim.trajectory), f.scene.file + " (simulated)");
  return f;
}

// The scene's render section, then the bench's size and backend, then `flags` (the command line's, a mode's).
RenderJob job_for(const Flight& flight, const std::vector<std::string>& args, const std::vector<std::string>& flags,
                  const std::string& out_dir) {
  RenderJob job;
  job.settings = settings_from_scene(flight.scene);
  std::vector<std::string> overrides = {"--width", arg(args, "--width", "1280"), "--height", arg(args, "--height", "720"),
                                        "--gl", arg(args, "--gl", "osmesa")};
  overrides.insert(overrides.end(), flags.begin(), flags.end());
  apply_render_overrides(job.settings, overrides);
  job.airframe = flight.scene.airframe;
  job.trajectory = flight.trajectory.get();
  job.out_dir = out_dir;
  job.quiet = true;
  return job;
}

struct EndToEnd {
  RenderResult result;
  double wall_s = 0.0, cpu_s = 0.0;
};

EndToEnd render_end_to_end(const RenderJob& job_in) {
  RenderJob job = job_in;
  const auto hud = make_hud_overlay(job.settings, *job.trajectory, "default");
  job.overlays = {hud.get()};
  const double t0 = now_s(), c0 = cpu_s();
  EndToEnd e;
  e.result = render_trajectory(job);
  e.wall_s = now_s() - t0;
  e.cpu_s = cpu_s() - c0;
  return e;
}

// CPU seconds of each stage over all frames, one stage after the other in this thread.
struct Stages {
  RenderStageTimes view;
  double hud_s = 0.0, yuv_s = 0.0, x264_s = 0.0;
  int64_t frames = 0;
};

Stages stages_alone(const RenderJob& job, const std::string& out_dir) {
  const RenderSettings& s = job.settings;
  const TrajectorySampler& trajectory = *job.trajectory;
  const FrameTimes times = frame_times(s, trajectory);
  const CameraRig rig(s.camera, trajectory, build_airframe_model(job.airframe).radius_m, s.ground_height_m);
  GlDevice device(s.backend, cpu_raster_threads(job, std::thread::hardware_concurrency()));
  FrameRenderer renderer(device, s, job.airframe, trajectory);
  const auto hud = make_hud_overlay(s, trajectory, "default");
  VideoEncoder encoder((std::filesystem::path(out_dir) / "stages.mp4").string(),
                       VideoOptions{s.width_px, s.height_px, s.fps, s.crf, s.x264_preset});
  RgbaToYuv420 yuv(s.width_px, s.height_px);  // the encoder's conversion again, alone, for its share
  std::vector<uint8_t> planes(size_t(s.width_px) * size_t(s.height_px) * 2);
  uint8_t* const plane_ptrs[3] = {planes.data(), planes.data() + s.width_px * s.height_px,
                                  planes.data() + s.width_px * s.height_px * 5 / 4};
  const int strides[3] = {s.width_px, s.width_px / 2, s.width_px / 2};
  Stages out;
  renderer.measure_stages(&out.view);
  Image image;
  for (int64_t k = 0; k < times.count; ++k) {
    const double t = times.at(k);
    renderer.render(t, rig.at(t), s.width_px, s.height_px, image);
    const double c0 = cpu_s();
    hud->draw(t, image);
    const double c1 = cpu_s();
    yuv.convert(image, plane_ptrs, strides);
    const double c2 = cpu_s();
    encoder.add_frame(image);  // converts again (counted in yuv_s), then x264
    const double c3 = cpu_s();
    out.hud_s += c1 - c0, out.yuv_s += c2 - c1, out.x264_s += (c3 - c2) - (c2 - c1);
  }
  const double c4 = cpu_s();
  encoder.finish();
  out.x264_s += cpu_s() - c4;
  out.frames = times.count;
  return out;
}

std::string stage_text(const Stages& st) {
  const double ms = 1e3 / double(std::max<int64_t>(1, st.frames));
  char line[256];
  std::snprintf(line, sizeof line, "%6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f", ms * st.view.shadows_s,
                ms * st.view.view_s, ms * st.view.resolve_s, ms * st.view.readback_s, ms * st.hud_s, ms * st.yuv_s,
                ms * st.x264_s);
  return line;
}

constexpr const char* kStageHeader = "shadow   view    AA   read    HUD    YUV   x264";

void headline(const Flight& flight, const std::vector<std::string>& args, const std::string& out_dir) {
  const RenderJob job = job_for(flight, args, args, out_dir);
  const EndToEnd e = render_end_to_end(job);
  const RenderSettings& s = job.settings;
  const auto frames = static_cast<double>(e.result.frames);
  std::printf("end to end (simulate %.0f s + render + encode), %s, %dx%d, %g fps, camera %s, aa %s, shadows %s, HUD, "
              "CRF %d %s\n",
              flight.scene.simulation.duration_s, flight.scene.file.c_str(), s.width_px, s.height_px, s.fps,
              camera_mode_info(s.camera.mode).name, aa_mode_name(s).c_str(), s.shadows ? "on" : "off", s.crf,
              s.x264_preset.c_str());
  std::printf("  backend        %s\n", e.result.backend.c_str());
  std::printf("  simulate       %.3f s\n", flight.simulate_wall_s);
  std::printf("  render+encode  %.3f s  (%lld frames, %.1f frames/s)\n", e.wall_s, static_cast<long long>(e.result.frames),
              frames / e.wall_s);
  std::printf("  total          %.3f s  (%.1f frames/s end to end)\n", flight.simulate_wall_s + e.wall_s,
              frames / (flight.simulate_wall_s + e.wall_s));
  std::printf("  peak RSS       %.1f MiB\n", peak_rss_mb());
  std::printf("  CPU            %.3f s (all threads, render+encode)\n", e.cpu_s);
  if (arg(args, "--stages", "1") == "0") return;
  const Stages st = stages_alone(job, out_dir);
  std::printf("  stages alone, CPU ms per frame (%lld frames, one thread):\n    %s\n    %s\n",
              static_cast<long long>(st.frames), kStageHeader, stage_text(st).c_str());
}

// Every camera mode at every quality preset on the scene's flight: end to end, then per stage.
void modes(const Flight& flight, const std::vector<std::string>& args, const std::string& out_dir) {
  std::printf("camera modes x quality presets, %s, render + encode only (simulated once: %.3f s)\n",
              flight.scene.file.c_str(), flight.simulate_wall_s);
  std::printf("  %-8s %-7s %8s %8s   CPU ms per frame, stages alone: %s\n", "quality", "camera", "wall s", "CPU s",
              kStageHeader);
  for (const std::string& quality : quality_names()) {
    for (const char* camera : {"fixed", "follow", "chase", "orbit", "auto"}) {
      std::vector<std::string> flags = args;
      flags.insert(flags.end(), {"--quality", quality, "--camera", camera});
      const RenderJob job = job_for(flight, args, flags, out_dir);
      const EndToEnd e = render_end_to_end(job);
      const std::string stages = arg(args, "--stages", "1") == "0" ? "" : stage_text(stages_alone(job, out_dir));
      std::printf("  %-8s %-7s %8.3f %8.3f   %s\n", quality.c_str(), camera, e.wall_s, e.cpu_s, stages.c_str());
      std::fflush(stdout);
    }
  }
}

// A moving gradient: cheap to make, not trivially compressible.
void fill_frame(Image& image, int k) {
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>((x + 3 * k) & 255);
      p[1] = static_cast<uint8_t>((y + k) & 255);
      p[2] = static_cast<uint8_t>(128 + 60 * std::sin(0.02 * (x - y + 5 * k)));
      p[3] = 255;
    }
  }
}

void encoder_only(int width, int height, const std::string& out_dir) {
  constexpr int kFrames = 300;
  std::vector<Image> frames(30, Image(width, height));
  for (int k = 0; k < 30; ++k) fill_frame(frames[static_cast<size_t>(k)], k);
  VideoOptions o;
  o.width_px = width;
  o.height_px = height;
  const double t0 = now_s(), c0 = cpu_s();
  VideoEncoder encoder((std::filesystem::path(out_dir) / "encoder_only.mp4").string(), o);
  for (int k = 0; k < kFrames; ++k) encoder.add_frame(frames[static_cast<size_t>(k % 30)]);
  encoder.finish();
  const double dt = now_s() - t0;
  std::printf("  stage: x264 alone (swscale RGBA->yuv420p + libx264 CRF %d %s, %dx%d, %d synthetic frames)\n",
              o.crf, o.preset.c_str(), width, height, kFrames);
  std::printf("         %.3f s wall, %.3f s CPU (%.1f frames/s)\n", dt, cpu_s() - c0, kFrames / dt);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string out_dir = arg(args, "--out", "out/bench_render");
  std::filesystem::create_directories(out_dir);
  try {
    const Flight flight = fly(args, std::stod(arg(args, "--seconds", "10")));
    if (std::find(args.begin(), args.end(), "--modes") != args.end()) {
      std::vector<std::string> rest;  // the render flags, without --modes
      for (const std::string& a : args) {
        if (a != "--modes") rest.push_back(a);
      }
      headline(flight, rest, out_dir);
      modes(flight, rest, out_dir);
      return 0;
    }
    headline(flight, args, out_dir);
    if (arg(args, "--stages", "1") != "0") encoder_only(std::stoi(arg(args, "--width", "1280")), std::stoi(arg(args, "--height", "720")), out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
