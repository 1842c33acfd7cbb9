#include "render/video/video_probe.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/input_error.h"

namespace rotorlab {
namespace {

struct Demuxer {
  AVFormatContext* format = nullptr;
  int stream = -1;
  explicit Demuxer(const std::string& path) {
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
      throw InputError(path + ": cannot open video file");
    }
    if (avformat_find_stream_info(format, nullptr) < 0) throw InputError(path + ": cannot read the streams");
    stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream < 0) throw InputError(path + ": no video stream");
  }
  ~Demuxer() { avformat_close_input(&format); }
  AVStream* video() const { return format->streams[stream]; }
};

// Order of the top-level MP4 boxes: each starts with a 32-bit big-endian size and a 4-letter type.
bool moov_before_mdat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t offset = 0;
  for (int guard = 0; guard < 64; ++guard) {
    unsigned char header[16];
    in.seekg(static_cast<std::streamoff>(offset));
    if (!in.read(reinterpret_cast<char*>(header), 8)) return false;
    uint64_t size = (uint64_t{header[0]} << 24) | (uint64_t{header[1]} << 16) | (uint64_t{header[2]} << 8) | header[3];
    const std::string type(reinterpret_cast<char*>(header) + 4, 4);
    if (type == "moov") return true;
    if (type == "mdat") return false;
    if (size == 1) {  // 64-bit size follows
      if (!in.read(reinterpret_cast<char*>(header + 8), 8)) return false;
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | header[i];
    }
    if (size < 8) return false;
    offset += size;
  }
  return false;
}

}  // namespace

VideoInfo probe_video(const std::string& path) {
  Demuxer d(path);
  const AVStream* s = d.video();
  VideoInfo info;
  info.container = d.format->iformat->name;
  info.codec = avcodec_get_name(s->codecpar->codec_id);
  const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(s->codecpar->format));
  info.pixel_format = pix ? pix : "unknown";
  const char* profile = avcodec_profile_name(s->codecpar->codec_id, s->codecpar->profile);
  info.profile = profile ? profile : "";
  info.width_px = s->codecpar->width;
  info.height_px = s->codecpar->height;
  if (s->duration != AV_NOPTS_VALUE) info.duration_s = static_cast<double>(s->duration) * av_q2d(s->time_base);
  info.fps = av_q2d(s->avg_frame_rate);
  AVPacket* packet = av_packet_alloc();
  while (av_read_frame(d.format, packet) >= 0) {
    if (packet->stream_index == d.stream) ++info.frames;
    av_packet_unref(packet);
  }
  av_packet_free(&packet);
  info.index_at_front = moov_before_mdat(path);
  return info;
}

namespace {

Image to_rgba(const AVFrame* f) {
  Image out(f->width, f->height);
  SwsContext* sws = sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width, f->height,
                                   AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!sws) throw std::runtime_error("cannot create the YUV to RGBA converter");
  const int space = f->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
  const int* matrix = sws_getCoefficients(space);
  sws_setColorspaceDetails(sws, matrix, f->color_range == AVCOL_RANGE_JPEG ? 1 : 0, matrix, 1, 0, 1 << 16, 1 << 16);
  uint8_t* dst[1] = {out.rgba.data()};
  const int stride[1] = {out.width * 4};
  sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
  sws_freeContext(sws);
  return out;
}

}  // namespace

Image decode_video_frame(const std::string& path, int64_t index) {
  Demuxer d(path);
  const AVCodec* decoder = avcodec_find_decoder(d.video()->codecpar->codec_id);
  if (!decoder) throw std::runtime_error(path + ": no decoder for the video codec");
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> codec(avcodec_alloc_context3(decoder),
                                                                   [](AVCodecContext* c) { avcodec_free_context(&c); });
  avcodec_parameters_to_context(codec.get(), d.video()->codecpar);
  if (avcodec_open2(codec.get(), decoder, nullptr) < 0) throw std::runtime_error(path + ": cannot open the decoder");
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packet_owner(av_packet_alloc(), [](AVPacket* p) { av_packet_free(&p); });
  std::unique_ptr<AVFrame, void (*)(AVFrame*)> frame_owner(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
  AVPacket* packet = packet_owner.get();
  AVFrame* frame = frame_owner.get();
  int64_t decoded = 0;
  Image result;
  bool flushing = false;
  while (result.width == 0) {
    if (!flushing) {
      const int rc = av_read_frame(d.format, packet);
      if (rc < 0) {
        flushing = true;
        avcodec_send_packet(codec.get(), nullptr);
      } else {
        if (packet->stream_index == d.stream) avcodec_send_packet(codec.get(), packet);
        av_packet_unref(packet);
      }
    }
    int rc = 0;
    while (result.width == 0 && (rc = avcodec_receive_frame(codec.get(), frame)) >= 0) {
      if (decoded++ == index) result = to_rgba(frame);
      av_frame_unref(frame);
    }
    if (flushing && rc == AVERROR_EOF) break;
  }
  if (result.width == 0) {
    throw InputError(path + ": has " + std::to_string(decoded) + " frames; frame " + std::to_string(index) + " asked");
  }
  return result;
}

}  // namespace rotorlab
