#include "render/video/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include <sys/prctl.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "render/settings/setting_names.h"
#include "render/video/rgba_to_yuv.h"

namespace rotorlab {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

// Once per process, before the first encoder opens: libav* logs every encode's statistics to stderr, so
// only real errors are kept (the progress bar owns stderr). And x264 puts each frame of 2 MB or more on
// transparent huge pages (madvise MADV_HUGEPAGE); the kernel's khugepaged then turns every 2 MB range of them
// with a page in use into a whole huge page, slowly, over minutes: a 10-minute 1080p render's peak grew to
// 318 856 kB with them against 304 344 kB without, for no measurable speed (bench_render_bench
// 720p, paired: 0.985 of the wall time, 0.99 of the CPU without). PR_SET_THP_DISABLE is the process's switch; it
// fails only on kernels before 3.15, which then keep huge pages as before.
void set_up_process_once() {
  static const bool once = [] {
    av_log_set_level(AV_LOG_ERROR);
    prctl(PR_SET_THP_DISABLE, 1, 0, 0, 0);
    return true;
  }();
  (void)once;
}

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + av_error(code));
}

}  // namespace

void check_video_options(const VideoOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0) {
    throw InputError("video size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                     ": width and height must be positive");
  }
  if (o.width_px % 2 != 0 || o.height_px % 2 != 0) {
    throw InputError("video size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                     ": H.264 with yuv420p needs an even width and height (e.g. 1280x720, 1920x1080, 320x180)");
  }
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) {
    char fps[32];
    std::snprintf(fps, sizeof(fps), "%g", o.fps);
    throw InputError(std::string("fps ") + fps + ": must be > 0 and at most 1000");
  }
  if (o.crf < 0 || o.crf > 51) {
    throw InputError("crf " + std::to_string(o.crf) + ": must be 0 (lossless) .. 51 (smallest); 22 is the default");
  }
  const std::vector<std::string>& presets = x264_presets();
  if (std::find(presets.begin(), presets.end(), o.preset) == presets.end()) {
    std::string list;
    for (const auto& p : presets) list += (list.empty() ? "" : ", ") + p;
    throw InputError("x264 preset '" + o.preset + "': allowed: " + list);
  }
}

struct VideoEncoder::State {
  std::string path, tmp_path;
  std::unique_ptr<AtomicFile> file;  // the unique temporary libav writes by name; removed unless finished
  VideoOptions options;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::unique_ptr<RgbaToYuv420> converter;  // only the rows that changed since the last frame
  int64_t frames = 0;
  bool file_open = false;
  bool done = false;

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format && file_open) avio_closep(&format->pb);
    avformat_free_context(format);
  }

  void open();
  void open_codec();
  void open_converter();
  // Sends `f` (nullptr: flush) and writes every packet the encoder returns.
  void encode(AVFrame* f);
};

void VideoEncoder::State::open_codec() {
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw std::runtime_error("libavcodec was built without libx264; cannot encode H.264");
  codec = avcodec_alloc_context3(h264);
  if (!codec) throw std::runtime_error("out of memory (codec context)");
  const AVRational rate = av_d2q(options.fps, 100000);  // 30 -> 30/1, 29.97 -> 2997/100
  codec->width = options.width_px;
  codec->height = options.height_px;
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  codec->framerate = rate;
  codec->time_base = av_inv_q(rate);  // one tick per frame: pts = frame index
  codec->gop_size = static_cast<int>(options.fps * 2.0 + 0.5);  // a key frame every 2 s for seeking
  // BT.709, limited range: what HD players assume; the converter below uses the same matrix.
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  codec->color_range = AVCOL_RANGE_MPEG;
  // One thread on two cores or fewer: the renderer keeps the other core busy and slice threads only take
  // turns with it (bench_render_bench paired: 0.94 of the wall time with one, still and moving
  // cameras alike, the same CPU). At most four (slice) threads elsewhere: x264 would pick 1.5 per core, 24
  // on a 16-core machine, each with its own buffers; four outrun the renderer everywhere we measured.
  const unsigned cores = std::thread::hardware_concurrency();
  codec->thread_count = cores <= 2 ? 1 : static_cast<int>(std::min(cores, 4u));
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "preset", options.preset.c_str(), 0);
  av_dict_set(&opts, "crf", std::to_string(options.crf).c_str(), 0);
  // Slice threads and a short lookahead: x264 then holds a few frames instead of a set per frame thread
  // (peak RSS of a whole render, bench_render_bench: 1080p 433 -> 351 MB, 720p 266 -> 230 MB). x264 alone
  // gets slower (720p 125 -> 95 frames/s) but the renderer is the bottleneck: end to end is unchanged.
  // Above 1280x720 also no B-pyramid: a B-frame used as a reference makes x264 keep 4 decoded frames instead of
  // 2 (12 MB each at 1080p: peak 316 -> 293 MB, bench_render_bench 1080p); measured on the default scene's
  // 1080p clip against a lossless encode: PSNR 44.34 -> 44.32 dB, the file 0.3 % smaller.
  // The macroblock tree (which spends bits where later frames reuse them) stays on in superfast, which turns
  // it off: the lecture preset's moving and still cameras alike then code at superfast's speed in a file
  // 18-31 % larger than veryfast's at a higher PSNR (docs/rendering.md "Quality presets"). ultrafast keeps
  // x264's choice (no B-frames: the tree there costs 2 dB at the same CRF).
  const bool large = int64_t(options.width_px) * options.height_px > 1280 * 720;
  std::string params = "sliced-threads=1:rc-lookahead=4";
  if (large) params += ":b-pyramid=none";
  if (options.preset == "superfast") params += ":mbtree=1";
  av_dict_set(&opts, "x264-params", params.c_str(), 0);
  const int rc = avcodec_open2(codec, h264, &opts);
  av_dict_free(&opts);
  check(rc, "cannot open the libx264 encoder");
  stream = avformat_new_stream(format, nullptr);
  if (!stream) throw std::runtime_error("out of memory (stream)");
  stream->time_base = codec->time_base;  // a hint; the muxer may choose a finer one in write_header
  stream->avg_frame_rate = rate;
  check(avcodec_parameters_from_context(stream->codecpar, codec), "cannot copy codec parameters");
}

void VideoEncoder::State::open_converter() {
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (!frame || !packet) throw std::runtime_error("out of memory (frame)");
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = options.width_px;
  frame->height = options.height_px;
  check(av_frame_get_buffer(frame, 0), "cannot allocate a video frame");
  converter = std::make_unique<RgbaToYuv420>(options.width_px, options.height_px);
}

void VideoEncoder::State::open() {
  set_up_process_once();
  check_video_options(options);
  check(avformat_alloc_output_context2(&format, nullptr, "mp4", tmp_path.c_str()), "cannot set up an MP4 file");
  open_codec();
  open_converter();
  const int rc = avio_open(&format->pb, tmp_path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw std::runtime_error(tmp_path + ": cannot create file: " + av_error(rc));
  file_open = true;
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "movflags", "+faststart", 0);
  const int hr = avformat_write_header(format, &opts);
  av_dict_free(&opts);
  check(hr, path + ": cannot write the MP4 header");
}

void VideoEncoder::State::encode(AVFrame* f) {
  check(avcodec_send_frame(codec, f), "H.264 encoding failed");
  for (;;) {
    const int rc = avcodec_receive_packet(codec, packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    check(rc, "H.264 encoding failed");
    if (packet->duration == 0) packet->duration = 1;  // one frame: the last frame then counts in the duration
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int wr = av_interleaved_write_frame(format, packet);  // takes ownership of the packet's data
    check(wr, path + ": cannot write it (disk full?)");
  }
}

VideoEncoder::VideoEncoder(const std::string& path, const VideoOptions& options) : state_(new State) {
  state_->path = path;
  state_->file = std::make_unique<AtomicFile>(path);
  state_->tmp_path = state_->file->temporary_path();
  state_->options = options;
  state_->open();
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add_frame(const Image& image) {
  State& s = *state_;
  if (s.done) throw std::logic_error("VideoEncoder::add_frame after finish");
  if (image.width != s.options.width_px || image.height != s.options.height_px) {
    throw std::invalid_argument("frame is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                ", video is " + std::to_string(s.options.width_px) + "x" +
                                std::to_string(s.options.height_px));
  }
  check(av_frame_make_writable(s.frame), "cannot reuse the video frame");  // the encoder may still hold it
  // The frame keeps the last conversion (av_frame_make_writable copies it if the encoder still held it).
  s.converter->convert(image, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames++;
  s.encode(s.frame);
}

void VideoEncoder::finish() {
  State& s = *state_;
  if (s.done) return;
  if (s.frames == 0) throw std::runtime_error(s.path + ": no frames to encode (empty time range?)");
  s.encode(nullptr);  // flush delayed (B-)frames
  check(av_write_trailer(s.format), s.path + ": cannot finish the MP4 (disk full?)");
  check(avio_closep(&s.format->pb), s.path + ": cannot close the file (disk full?)");
  s.file_open = false;
  s.file->commit_written_by_name();
  s.done = true;
}

void VideoEncoder::abort() {
  if (state_->done) return;
  state_.reset(new State);  // frees everything and removes the temporary file
  state_->done = true;
}

int64_t VideoEncoder::frames_added() const { return state_->frames; }
const std::string& VideoEncoder::temporary_path() const { return state_->tmp_path; }

}  // namespace rotorlab
