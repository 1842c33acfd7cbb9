// The render pipeline with a synthetic 3D view (no OpenGL): frame times, outputs, overlays, and that
// failures and Ctrl-C leave nothing under the final names. The OpenGL path is tested in render_cli_test.
#include "render/pipeline/render_pipeline.h"

#include <gtest/gtest.h>

#include "tests/support/output_state.h"

#include <filesystem>
#include <mutex>
#include <set>

#include "core/input_error.h"
#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/video/video_probe.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(ROTORLAB_BINARY_DIR) / "test_scratch" / "render_pipeline" / name;
  fs::remove_all(dir);
  return dir;
}

// A straight 0..2 s flight along x.
TrajectorySampler line_flight() {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
  for (int i = 0; i <= 20; ++i) table.append({0.1 * i, 0.1 * i, 0, 1, 1, 0, 0, 0});
  return TrajectorySampler(table, "line");
}

// Smooth picture that encodes t: brightness ramps with t, plus a gradient across x.
Image synthetic_view(double t_s, int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>(40 + 100 * t_s);
      p[1] = static_cast<uint8_t>(x * 200 / w);
      p[2] = static_cast<uint8_t>(y * 200 / h);
      p[3] = 255;
    }
  }
  return image;
}

class SyntheticView : public ViewSource {
 public:
  explicit SyntheticView(std::vector<double>* times) : times_(times) {}
  void render(double t_s, const CameraPose&, int w, int h, Image& out) override {
    if (times_) times_->push_back(t_s);
    out = synthetic_view(t_s, w, h);
  }
  std::string description() const override { return "synthetic"; }

 private:
  std::vector<double>* times_;
};

ViewSourceFactory synthetic(std::vector<double>* times = nullptr) {
  return [times](const RenderJob&, const RunView&) { return std::make_unique<SyntheticView>(times); };
}

RenderJob small_job(const TrajectorySampler& trajectory, const fs::path& dir) {
  RenderJob job;
  job.settings.width_px = 64;
  job.settings.height_px = 48;
  job.settings.fps = 10;
  job.trajectory = &trajectory;
  job.out_dir = dir.string();
  job.quiet = true;
  return job;
}

// An overlay that fails or asks the render to stop (as app/'s Ctrl-C handler does) at a given time.
class TrapOverlay : public FrameOverlay {
 public:
  enum class Action { kThrow, kStop };
  TrapOverlay(double at_s, Action action, StopRequest* stop = nullptr) : at_s_(at_s), action_(action), stop_(stop) {}
  void draw(double t_s, Image&) const override {
    if (t_s < at_s_) return;
    if (action_ == Action::kThrow) throw std::runtime_error("disk on fire");
    stop_->request();
  }

 private:
  double at_s_;
  Action action_;
  StopRequest* stop_;
};

void expect_no_outputs(const fs::path& dir) {
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_TRUE(testing::temporaries_in(dir.string()).empty()) << testing::temporaries_in(dir.string()).front();
}

TEST(FrameTimes, CountAndStepFollowFpsSpeedAndSpan) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
  table.append({0, 0, 0, 0, 1, 0, 0, 0});
  table.append({10, 0, 0, 0, 1, 0, 0, 0});
  const TrajectorySampler s(table, "m");
  RenderSettings r;
  r.fps = 30;
  FrameTimes f = frame_times(r, s);
  EXPECT_EQ(f.count, 300);  // 10 s x 30 fps: a 10.0 s video
  EXPECT_NEAR(f.at(299), 299.0 / 30.0, 1e-12);
  r.playback_speed = 2;     // time-lapse: 5 s of video
  EXPECT_EQ(frame_times(r, s).count, 150);
  EXPECT_NEAR(frame_times(r, s).step_s, 2.0 / 30.0, 1e-12);
  r.playback_speed = 0.5;   // slow motion: 20 s of video
  EXPECT_EQ(frame_times(r, s).count, 600);
  r = {};
  r.fps = 10;
  r.start_s = 2;
  r.end_s = 4.05;
  f = frame_times(r, s);
  EXPECT_EQ(f.count, 21);   // ceil(20.5)
  EXPECT_DOUBLE_EQ(f.at(0), 2.0);
  r.start_s = 5;
  r.end_s = 5;
  EXPECT_THROW(frame_times(r, s), InputError);
  r.start_s = 11;
  r.end_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(frame_times(r, s), InputError);
  r.start_s = 0;
  r.end_s = 12;
  EXPECT_THROW(frame_times(r, s), InputError);
}

TrajectorySampler still_flight(double end_s) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
  table.append({0, 0, 0, 0, 1, 0, 0, 0});
  table.append({end_s, 0, 0, 0, 1, 0, 0, 0});
  return TrajectorySampler(table, "m");
}

// 30 fps, base speed 1, 8..10 s at 0.5: 0..8 s is 240 frames at 1/30 s each, 8..10 s takes 4 s of video =
// 120 frames at 1/60 s each, then 10..20 s is 300 frames at 1/30 s: 660 frames in one video.
TEST(FrameTimes, SlowSegmentIntegratesThePiecewiseSpeed) {
  const TrajectorySampler s = still_flight(20.0);
  RenderSettings r;
  r.fps = 30;
  r.speed_segments = {{8.0, 10.0, 0.5}};
  const FrameTimes f = frame_times(r, s);
  EXPECT_EQ(f.count, 660);
  int in_segment = 0;
  for (int64_t i = 0; i < f.count; ++i) in_segment += f.at(i) >= 8.0 && f.at(i) < 10.0;
  EXPECT_EQ(in_segment, 120);
  for (int64_t i = 0; i < 240; ++i) EXPECT_DOUBLE_EQ(f.at(i), static_cast<double>(i) / 30.0) << i;
  for (int64_t i = 240; i < 360; ++i) EXPECT_NEAR(f.at(i), 8.0 + (static_cast<double>(i) - 240.0) / 60.0, 1e-12) << i;
  for (int64_t i = 360; i < 660; ++i) EXPECT_NEAR(f.at(i), 10.0 + (static_cast<double>(i) - 360.0) / 30.0, 1e-12) << i;
  EXPECT_EQ(f.at(240), 8.0);   // the boundary frames land exactly on the segment's ends
  EXPECT_EQ(f.at(360), 10.0);
}

// Base speed 2 (a frame covers 1/15 s), 4..6 s at 0.25 (1/120 s): 60 + 240 + 210 = 510 frames; the segment
// speed is absolute, not multiplied by the base.
TEST(FrameTimes, SlowSegmentsReplaceTheBaseSpeedAndClipToTheSpan) {
  const TrajectorySampler s = still_flight(20.0);
  RenderSettings r;
  r.fps = 30;
  r.playback_speed = 2;
  r.speed_segments = {{4.0, 6.0, 0.25}};
  FrameTimes f = frame_times(r, s);
  EXPECT_EQ(f.count, 60 + 240 + 210);
  EXPECT_NEAR(f.at(59), 59.0 / 15.0, 1e-12);
  EXPECT_NEAR(f.at(60 + 120), 4.0 + 120.0 / 120.0, 1e-12);
  EXPECT_NEAR(f.at(300 + 15), 6.0 + 1.0, 1e-12);
  // Rendering 5..8 s only: 1 s of the segment (120 frames) then 2 s at speed 2 (30 frames).
  r.start_s = 5.0;
  r.end_s = 8.0;
  f = frame_times(r, s);
  EXPECT_EQ(f.count, 150);
  EXPECT_NEAR(f.at(60), 5.5, 1e-12);
  EXPECT_NEAR(f.at(135), 7.0, 1e-12);
  // A segment wholly outside the rendered span is a typo, not a no-op.
  r.speed_segments = {{9.0, 10.0, 0.5}};
  try {
    frame_times(r, s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segment 9:10@0.5 lies outside the rendered span"), std::string::npos) << e.what();
  }
}

TEST(RenderPipeline, VideoAndFramesSampleTheTrajectoryAtFpsAndSpeed) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("video_frames");
  RenderJob job = small_job(flight, dir);
  job.frames = true;
  job.settings.start_s = 0.5;
  job.settings.playback_speed = 0.5;  // slow motion: 1.5 s of flight over 3 s of video
  std::vector<double> times;
  const RenderResult r = render_trajectory(job, synthetic(&times));
  EXPECT_EQ(r.frames, 30);
  EXPECT_EQ(r.backend, "synthetic");
  ASSERT_EQ(times.size(), 30u);
  for (size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 0.5 + 0.05 * static_cast<double>(k), 1e-12);

  const VideoInfo info = probe_video((dir / "video.mp4").string());
  EXPECT_EQ(info.frames, 30);
  EXPECT_NEAR(info.duration_s, 3.0, 1e-6);
  EXPECT_EQ(info.width_px, 64);
  EXPECT_TRUE(testing::temporaries_in(dir.string()).empty());
  EXPECT_FALSE(fs::exists(dir / "frames" / "00030.png"));
  for (int k : {0, 17, 29}) {
    char name[16];
    std::snprintf(name, sizeof(name), "%05d.png", k);
    const Image png = read_png((dir / "frames" / name).string());
    EXPECT_EQ(png.rgba, synthetic_view(times[static_cast<size_t>(k)], 64, 48).rgba) << name;
    EXPECT_GE(psnr_db(decode_video_frame((dir / "video.mp4").string(), k), png), 35.0) << name;
  }
}

TEST(RenderPipeline, FramesOnlyWritesNoVideo) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("frames_only");
  RenderJob job = small_job(flight, dir);
  job.video = false;
  job.frames = true;
  job.settings.start_s = 1.0;
  job.settings.end_s = 1.5;
  EXPECT_EQ(render_trajectory(job, synthetic()).frames, 5);
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "00004.png"));
}

// Gives the 3D view the right half of the frame and paints a marker at the top-left.
class SidePanel : public FrameOverlay {
 public:
  PixelRect view_rect(int w, int h) const override { return {w / 2, 0, w / 2, h}; }
  void draw(double, Image& frame) const override {
    uint8_t* p = frame.pixel(1, 1);
    p[0] = 255, p[1] = 255, p[2] = 0, p[3] = 255;
  }
};

TEST(RenderPipeline, StillUsesTheFirstOverlaysViewRect) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("still");
  RenderJob job = small_job(flight, dir);
  job.still_s = 1.25;
  const SidePanel panel;
  job.overlays = {&panel};
  const RenderResult r = render_trajectory(job, synthetic());
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(fs::path(r.outputs[0]).filename(), "still_1.250s.png");
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  const Image still = read_png(r.outputs[0]);
  const Image view = synthetic_view(1.25, 32, 48);
  EXPECT_EQ(still.width, 64);
  for (int y : {0, 20, 47}) {
    for (int x : {0, 13, 31}) EXPECT_EQ(std::vector<uint8_t>(still.pixel(32 + x, y), still.pixel(32 + x, y) + 4),
                                        std::vector<uint8_t>(view.pixel(x, y), view.pixel(x, y) + 4));
  }
  EXPECT_EQ(still.pixel(1, 1)[0], 255);  // the overlay drew after the view
  EXPECT_EQ(still.pixel(1, 1)[2], 0);
  EXPECT_LT(still.pixel(20, 30)[0], 40);  // panel background, not the view
}

TEST(RenderPipeline, StillOutsideTheFlightIsInputError) {
  const TrajectorySampler flight = line_flight();
  RenderJob job = small_job(flight, fresh_dir("still_outside"));
  job.still_s = 7.0;
  EXPECT_THROW(render_trajectory(job, synthetic()), InputError);
}

TEST(RenderPipeline, AStopRequestMidwayLeavesNothingUnderTheFinalNames) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("stop");
  RenderJob job = small_job(flight, dir);
  job.frames = true;
  StopRequest stop;
  job.stop = &stop;
  const TrapOverlay trap(0.5, TrapOverlay::Action::kStop, &stop);
  job.overlays = {&trap};
  EXPECT_THROW(render_trajectory(job, synthetic()), RenderInterrupted);
  expect_no_outputs(dir);
}

TEST(RenderPipeline, FailureMidwayLeavesNothingUnderTheFinalNames) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("failure");
  RenderJob job = small_job(flight, dir);
  job.frames = true;
  const TrapOverlay trap(0.3, TrapOverlay::Action::kThrow);
  job.overlays = {&trap};
  try {
    render_trajectory(job, synthetic());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk on fire");
  }
  expect_no_outputs(dir);
}

TEST(RenderPipeline, PngWriterFailureAlsoStopsTheVideo) {
  // The frames folder vanishes mid-render (a full or unmounted disk): the PNG thread fails, which must
  // cancel the video too, and neither output appears.
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("png_failure");
  RenderJob job = small_job(flight, dir);
  job.frames = true;
  class VanishingDisk : public ViewSource {
   public:
    explicit VanishingDisk(fs::path dir) : dir_(std::move(dir)) {}
    void render(double t_s, const CameraPose&, int w, int h, Image& out) override {
      if (t_s >= 0.5) {  // the frames' temporary folder, frames.tmp.PID.RANDOM
        for (const std::string& tmp : testing::temporaries_in(dir_.string())) {
          if (fs::is_directory(tmp)) fs::remove_all(tmp);
        }
      }
      out = synthetic_view(t_s, w, h);
    }
   private:
    fs::path dir_;
  };
  EXPECT_THROW(render_trajectory(job, [&](const RenderJob&, const RunView&) { return std::make_unique<VanishingDisk>(dir); }),
               std::runtime_error);
  expect_no_outputs(dir);
}

TEST(RenderPipeline, ViewThatCannotStartLeavesNothing) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("no_gl");
  RenderJob job = small_job(flight, dir);
  const ViewSourceFactory broken = [](const RenderJob&, const RunView&) -> std::unique_ptr<ViewSource> {
    throw std::runtime_error("no OpenGL here");
  };
  EXPECT_THROW(render_trajectory(job, broken), std::runtime_error);
  expect_no_outputs(dir);
}

TEST(RenderPipeline, OddVideoSizeIsRefusedBeforeRendering) {
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("odd");
  RenderJob job = small_job(flight, dir);
  job.settings.width_px = 65;
  std::vector<double> times;
  EXPECT_THROW(render_trajectory(job, synthetic(&times)), InputError);
  EXPECT_TRUE(times.empty());
  expect_no_outputs(dir);
}

TEST(RenderPipeline, ALongRenderCyclesTheSameFewBuffers) {
  // 480 frames through kFrameBuffers buffers: the view is handed the same few images again and again.
  const TrajectorySampler flight = line_flight();
  const fs::path dir = fresh_dir("long");
  RenderJob job = small_job(flight, dir);
  job.settings.width_px = 16;
  job.settings.height_px = 16;
  job.settings.fps = 240;
  std::set<const uint8_t*> buffers;
  class AddressView : public ViewSource {
   public:
    explicit AddressView(std::set<const uint8_t*>* seen) : seen_(seen) {}
    void render(double t_s, const CameraPose&, int w, int h, Image& out) override {
      if (out.width != w || out.height != h) out = Image(w, h);
      out.rgba.assign(out.rgba.size(), static_cast<uint8_t>(t_s * 100));
      seen_->insert(out.rgba.data());
    }
   private:
    std::set<const uint8_t*>* seen_;
  };
  const RenderResult r = render_trajectory(job, [&](const RenderJob&, const RunView&) { return std::make_unique<AddressView>(&buffers); });
  EXPECT_EQ(r.frames, 480);
  EXPECT_LE(buffers.size(), static_cast<size_t>(kFrameBuffers));
  EXPECT_EQ(probe_video((dir / "video.mp4").string()).frames, 480);
}

TEST(RenderPipeline, FewerBuffersInFlightForLargeFrames) {
  // At most 16 MiB of RGBA frames queued (4 x 3.7 MB at 720p), never fewer than one drawn plus one encoded.
  EXPECT_EQ(frame_buffers(320, 180), kFrameBuffers);
  EXPECT_EQ(frame_buffers(1280, 720), 4);
  EXPECT_EQ(frame_buffers(1920, 1080), 2);  // 8.3 MB each
  EXPECT_EQ(frame_buffers(3840, 2160), 2);
}

TEST(RenderPipeline, NoRasteriserThreadsOnTwoCoresOnlyWhenEveryViewKeepsAStillFrame) {
  RenderJob job;
  for (CameraMode still : {CameraMode::kAuto, CameraMode::kFixed, CameraMode::kTop, CameraMode::kSide}) {
    job.settings.camera.mode = still;
    EXPECT_EQ(cpu_raster_threads(job, 2), 0);
    EXPECT_EQ(cpu_raster_threads(job, 1), 0);
    EXPECT_EQ(cpu_raster_threads(job, 4), -1);  // cores to spare: Mesa's default
  }
  for (CameraMode moving : {CameraMode::kFollow, CameraMode::kOrbit, CameraMode::kChase}) {
    job.settings.camera.mode = moving;
    EXPECT_EQ(cpu_raster_threads(job, 2), -1);
  }
  job.settings.camera.mode = CameraMode::kAuto;
  for (int change = 0; change < 3; ++change) {  // each draws whole frames with a still camera too
    RenderJob whole = job;
    whole.settings.keep_still_frame = change != 0;
    whole.settings.fxaa = change == 1;
    whole.settings.msaa_whole_frame = change == 2;
    EXPECT_EQ(cpu_raster_threads(whole, 2), -1) << change;
  }
  RunView still_view, follow_view;
  follow_view.settings.camera.mode = CameraMode::kFollow;
  job.views = {still_view, still_view};
  EXPECT_EQ(cpu_raster_threads(job, 2), 0);
  job.views = {still_view, follow_view};  // one view draws whole frames: the threads help it
  EXPECT_EQ(cpu_raster_threads(job, 2), -1);
}

}  // namespace
}  // namespace rotorlab
