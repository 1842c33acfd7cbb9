#pragma once
// VideoProbe: reads an MP4 back with libavformat/libavcodec, to check what VideoEncoder wrote
// (tests, and the render command's own summary line).
#include <cstdint>
#include <string>

#include "render/image/image.h"

namespace rotorlab {

struct VideoInfo {
  std::string container;        // libavformat's name, e.g. "mov,mp4,m4a,3gp,3g2,mj2"
  std::string codec;            // e.g. "h264"
  std::string pixel_format;     // e.g. "yuv420p"
  std::string profile;          // e.g. "High"
  int width_px = 0;
  int height_px = 0;
  int64_t frames = 0;           // counted packet by packet (exact, not the header's estimate)
  double duration_s = 0.0;      // the video stream's duration from the container
  double fps = 0.0;             // average frame rate
  bool index_at_front = false;  // the 'moov' box precedes 'mdat' (+faststart)
};

// Throws InputError if the file is missing or has no video stream.
VideoInfo probe_video(const std::string& path);

// Decodes frame `index` (0-based, display order) to RGBA using the stream's colour matrix.
Image decode_video_frame(const std::string& path, int64_t index);

}  // namespace rotorlab
