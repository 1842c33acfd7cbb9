#include "render/render_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "render/airframe_model.h"
#include "render/frame_renderer.h"
#include "render/png_io.h"
#include "render/progress_bar.h"
#include "render/video_encoder.h"
#include "sim/input_error.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// Inside the trajectory's time span, to 1 ns (a time typed in seconds may miss an end by rounding).
bool within_flight(double t_s, const TrajectorySampler& trajectory) {
  return t_s >= trajectory.start_s() - 1e-9 && t_s <= trajectory.end_s() + 1e-9;
}

// ---- Ctrl-C: a flag set by the handler, checked by both threads once per frame.
// A lock-free atomic: safe to set from a signal handler and to read from every thread (a volatile
// sig_atomic_t is only the former).
std::atomic<int> g_interrupted{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void on_interrupt_signal(int) { g_interrupted = 1; }

// Installs the handler for SIGINT and SIGTERM while a render runs; restores the previous ones after.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction action = {};
    action.sa_handler = on_interrupt_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

// ---- The buffers in flight: a fixed set cycling free -> rendered -> encoded -> free.
struct FrameSlot {
  Image frame;
  Image view;   // the 3D view when an overlay gives it less than the whole frame
  int64_t index = 0;
  double t_s = 0.0;
  int pending = 0;  // consumers still using the frame (guarded by the pool's mutex)
};

// The threads that take each rendered frame: the video encoder and the PNG writer (with --frames), so
// PNG compression and H.264 encoding overlap too. A slot returns to the free list when all are done.
enum Consumer { kVideoConsumer = 0, kPngConsumer = 1, kConsumers = 2 };

class FramePool {
 public:
  FramePool(int n, std::vector<Consumer> consumers) : slots_(static_cast<size_t>(n)), consumers_(std::move(consumers)) {
    for (auto& s : slots_) free_.push_back(&s);
  }
  // Block until a slot is available; nullptr once cancelled (or, for take_ready, finished and drained).
  FrameSlot* take_free() { return take(free_, false); }
  FrameSlot* take_ready(Consumer c) { return take(ready_[c], true); }
  void put_ready(FrameSlot* s) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      s->pending = static_cast<int>(consumers_.size());
      for (Consumer c : consumers_) ready_[c].push_back(s);
    }
    changed_.notify_all();
  }
  void put_free(FrameSlot* s) {  // one consumer is done with the slot
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--s->pending > 0) return;
      free_.push_back(s);
    }
    changed_.notify_all();
  }
  void finish() { set_flag(finished_); }   // no more frames will be rendered
  void cancel() { set_flag(cancelled_); }  // stop now, on every side

 private:
  FrameSlot* take(std::deque<FrameSlot*>& queue, bool drains) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return cancelled_ || !queue.empty() || (finished_ && drains); });
    if (cancelled_ || queue.empty()) return nullptr;
    FrameSlot* s = queue.front();
    queue.pop_front();
    return s;
  }
  void set_flag(bool& flag) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      flag = true;
    }
    changed_.notify_all();
  }
  std::vector<FrameSlot> slots_;
  std::vector<Consumer> consumers_;
  std::deque<FrameSlot*> free_, ready_[kConsumers];
  std::mutex mutex_;
  std::condition_variable changed_;
  bool finished_ = false, cancelled_ = false;
};

// ---- The default 3D view: OpenGL through FrameRenderer.
class GlView : public ViewSource {
 public:
  explicit GlView(const RenderJob& job) : renderer_(job.settings, job.airframe, *job.trajectory) {}
  void render(double t_s, const CameraPose& camera, int w, int h, Image& out) override {
    renderer_.render(t_s, camera, w, h, out);
  }
  std::string description() const override { return renderer_.backend_description(); }

 private:
  FrameRenderer renderer_;
};

PixelRect view_rect(const RenderJob& job) {
  const int w = job.settings.width_px, h = job.settings.height_px;
  if (job.overlays.empty()) return {0, 0, w, h};
  const PixelRect r = job.overlays.front()->view_rect(w, h);
  if (r.x < 0 || r.y < 0 || r.width <= 0 || r.height <= 0 || r.x + r.width > w || r.y + r.height > h) {
    throw std::logic_error("an overlay's view_rect lies outside the frame");
  }
  return r;
}

// One finished frame: the 3D view (straight into the frame when it fills it), then the overlays.
void compose_frame(const RenderJob& job, ViewSource& view, const CameraPose& camera, double t_s, FrameSlot& slot) {
  const int w = job.settings.width_px, h = job.settings.height_px;
  const PixelRect r = view_rect(job);
  if (r.width == w && r.height == h) {
    view.render(t_s, camera, w, h, slot.frame);
  } else {
    if (slot.frame.width != w || slot.frame.height != h) slot.frame = Image(w, h);
    for (size_t i = 0; i < slot.frame.rgba.size(); i += 4) {  // panel background behind the overlays
      slot.frame.rgba[i] = 20, slot.frame.rgba[i + 1] = 22, slot.frame.rgba[i + 2] = 26, slot.frame.rgba[i + 3] = 255;
    }
    view.render(t_s, camera, r.width, r.height, slot.view);
    for (int y = 0; y < r.height; ++y) {
      std::copy_n(slot.view.pixel(0, y), static_cast<size_t>(r.width) * 4, slot.frame.pixel(r.x, r.y + y));
    }
  }
  if (slot.frame.width != w || slot.frame.height != h) throw std::logic_error("the 3D view has the wrong size");
  for (const FrameOverlay* o : job.overlays) o->draw(t_s, slot.frame);
}

void make_dir(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError("-o " + dir + ": cannot create the folder: " + error.message());
}

// 00000.png, 00001.png, ...: five digits, more when a render has more than 100000 frames, so the
// names always sort in frame order.
std::string frame_file(const fs::path& dir, int64_t index, int64_t count) {
  int digits = 5;
  for (int64_t n = 100000; n < count; n *= 10) ++digits;
  char name[32];
  std::snprintf(name, sizeof(name), "%0*lld.png", digits, static_cast<long long>(index));
  return (dir / name).string();
}

RenderResult render_still(const RenderJob& job, const ViewSourceFactory& make_view) {
  const TrajectorySampler& trajectory = *job.trajectory;
  const double t = *job.still_s;
  if (!within_flight(t, trajectory)) {
    throw InputError("--still " + std::to_string(t) + ": outside the trajectory, which covers " +
                     std::to_string(trajectory.start_s()) + " .. " + std::to_string(trajectory.end_s()) + " s");
  }
  make_dir(job.out_dir);
  std::unique_ptr<ViewSource> view = make_view(job);
  const CameraRig rig(job.settings.camera, trajectory, build_airframe_model(job.airframe).radius_m);
  FrameSlot slot;
  compose_frame(job, *view, rig.at(t), t, slot);
  RenderResult result;
  result.frames = 1;
  result.backend = view->description();
  result.outputs.push_back((fs::path(job.out_dir) / still_file_name(t)).string());
  write_png(result.outputs.back(), slot.frame);
  return result;
}

// Everything one video/frames render shares between its threads.
struct Run {
  const RenderJob& job;
  FrameTimes times;
  std::vector<Consumer> consumers;
  FramePool pool;
  std::unique_ptr<VideoEncoder> encoder;
  fs::path frames_tmp, frames_final;
  std::string backend;
  std::exception_ptr render_error, consumer_error[kConsumers];
  int64_t done[kConsumers] = {0, 0};  // each written by its own thread only, read after join
  explicit Run(const RenderJob& j)
      : job(j), times(frame_times(j.settings, *j.trajectory)), consumers(consumers_of(j)),
        pool(kFrameBuffers, consumers) {}
  static std::vector<Consumer> consumers_of(const RenderJob& j) {
    std::vector<Consumer> c;
    if (j.video) c.push_back(kVideoConsumer);
    if (j.frames) c.push_back(kPngConsumer);
    return c;
  }
};

void render_loop(Run& run, const ViewSourceFactory& make_view) {
  try {
    std::unique_ptr<ViewSource> view = make_view(run.job);
    run.backend = view->description();
    const CameraRig rig(run.job.settings.camera, *run.job.trajectory, build_airframe_model(run.job.airframe).radius_m);
    for (int64_t k = 0; k < run.times.count && !g_interrupted; ++k) {
      FrameSlot* slot = run.pool.take_free();
      if (!slot) return;
      slot->index = k;
      slot->t_s = run.times.at(k);
      compose_frame(run.job, *view, rig.at(slot->t_s), slot->t_s, *slot);
      run.pool.put_ready(slot);
    }
    run.pool.finish();
  } catch (...) {
    run.render_error = std::current_exception();
    run.pool.cancel();
  }
}

// One consumer thread. The first consumer (the video when there is one) drives the progress bar.
void consume_loop(Run& run, Consumer c) {
  try {
    const bool shows_progress = c == run.consumers.front() && !run.job.quiet && stderr_is_terminal();
    ProgressBar progress(run.times.count, shows_progress ? stderr : nullptr);
    while (FrameSlot* slot = run.pool.take_ready(c)) {
      if (g_interrupted) break;
      if (c == kVideoConsumer) run.encoder->add_frame(slot->frame);  // RGBA -> YUV420p (swscale) happens here
      if (c == kPngConsumer) write_png(frame_file(run.frames_tmp, slot->index, run.times.count), slot->frame, 1);
      run.pool.put_free(slot);
      progress.update(++run.done[c]);
    }
    if (!g_interrupted && run.done[c] == run.times.count) progress.finish();
  } catch (...) {
    run.consumer_error[c] = std::current_exception();
  }
  if (run.done[c] != run.times.count) run.pool.cancel();  // wakes the others if this one stopped early
}

bool all_done(const Run& run) {
  for (Consumer c : run.consumers) {
    if (run.done[c] != run.times.count) return false;
  }
  return true;
}

void replace_dir(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);  // frames of an earlier render of the same folder
  fs::rename(from, to);
}

RenderResult render_video(const RenderJob& job, const ViewSourceFactory& make_view) {
  Run run(job);
  make_dir(job.out_dir);
  const fs::path dir(job.out_dir);
  if (job.video) {
    run.encoder = std::make_unique<VideoEncoder>(
        (dir / "video.mp4").string(),
        VideoOptions{job.settings.width_px, job.settings.height_px, job.settings.fps, job.settings.crf,
                     job.settings.x264_preset});
  }
  if (job.frames) {
    run.frames_tmp = dir / "frames.tmp";
    run.frames_final = dir / "frames";
    fs::remove_all(run.frames_tmp);
    fs::create_directories(run.frames_tmp);
  }
  struct FramesCleanup {  // an exception below leaves no half-written frames folder
    const fs::path& tmp;
    ~FramesCleanup() {
      std::error_code ignored;
      if (!tmp.empty()) fs::remove_all(tmp, ignored);
    }
  } cleanup{run.frames_tmp};
  const auto start = std::chrono::steady_clock::now();
  std::thread render_thread(render_loop, std::ref(run), std::cref(make_view));
  std::vector<std::thread> consumer_threads;
  for (Consumer c : run.consumers) consumer_threads.emplace_back(consume_loop, std::ref(run), c);
  render_thread.join();
  for (auto& t : consumer_threads) t.join();
  if (run.render_error) std::rethrow_exception(run.render_error);
  for (const auto& e : run.consumer_error) {
    if (e) std::rethrow_exception(e);
  }
  if (g_interrupted || !all_done(run)) throw RenderInterrupted();

  RenderResult result;
  if (run.encoder) {
    run.encoder->finish();
    result.outputs.push_back((dir / "video.mp4").string());
  }
  if (job.frames) {
    replace_dir(run.frames_tmp, run.frames_final);
    result.outputs.push_back(run.frames_final.string());
  }
  result.frames = run.times.count;
  result.backend = run.backend;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

FrameTimes frame_times(const RenderSettings& settings, const TrajectorySampler& trajectory) {
  const double t0 = trajectory.start_s(), t1 = trajectory.end_s();
  const double start = std::isnan(settings.start_s) ? t0 : settings.start_s;
  const double end = std::isnan(settings.end_s) ? t1 : settings.end_s;
  const std::string span = "the trajectory covers " + std::to_string(t0) + " .. " + std::to_string(t1) + " s";
  if (!within_flight(start, trajectory)) throw InputError("start time " + std::to_string(start) + " s: " + span);
  if (!within_flight(end, trajectory)) throw InputError("end time " + std::to_string(end) + " s: " + span);
  if (!(settings.fps > 0.0) || !(settings.playback_speed > 0.0)) {
    throw InputError("fps and playback speed must be > 0");
  }
  FrameTimes times;
  times.start_s = start;
  times.step_s = settings.playback_speed / settings.fps;
  // 1e-9 absorbs rounding in (end - start) / step, so 10 s at 30 fps is 300 frames, not 301.
  times.count = static_cast<int64_t>(std::ceil((end - start) / times.step_s - 1e-9));
  if (times.count < 1) {
    throw InputError("start " + std::to_string(start) + " s and end " + std::to_string(end) +
                     " s span no video frame; the start must come before the end (" + span + ")");
  }
  return times;
}

std::string still_file_name(double t_s) {
  char name[64];
  std::snprintf(name, sizeof(name), "still_%.3fs.png", t_s);
  return name;
}

bool render_interrupt_requested() { return g_interrupted != 0; }

RenderResult render_trajectory(const RenderJob& job) {
  return render_trajectory(job, [](const RenderJob& j) -> std::unique_ptr<ViewSource> {
    return std::make_unique<GlView>(j);
  });
}

RenderResult render_trajectory(const RenderJob& job, const ViewSourceFactory& make_view) {
  if (!job.trajectory) throw std::invalid_argument("RenderJob without a trajectory");
  const InterruptGuard guard;
  if (job.still_s) return render_still(job, make_view);
  if (!job.video && !job.frames) throw std::invalid_argument("RenderJob asks for no output");
  return render_video(job, make_view);
}

}  // namespace rotorlab
