#pragma once
// VideoEncoder: RGBA frames -> H.264 (libx264 through libavcodec) in an MP4 (libavformat), yuv420p with
// BT.709 colour tags, +faststart (index at the front, so browsers and presentation software start playing
// at once). Frame k has pts k in a 1/fps time base: duration = frames / fps exactly.
//
// Atomic output: frames go to NAME.tmp.mp4 next to the final NAME.mp4; finish() renames it into place.
// Anything else (an exception, abort(), destruction without finish()) removes the temporary, so an
// interrupted or failed render never leaves a file under the final name.
//
// Odd sizes are refused (InputError): yuv420p stores chroma at half resolution, so H.264 needs even
// width and height. We do not pad silently, because a padded video would not be the size asked for.
#include <cstdint>
#include <memory>
#include <string>

#include "render/image/image.h"

namespace rotorlab {

struct VideoOptions {
  int width_px = 1280;
  int height_px = 720;
  double fps = 30.0;
  int crf = 22;                        // x264 constant rate factor, 0 (lossless) .. 51 (worst)
  std::string preset = "superfast";    // x264 preset: ultrafast .. placebo
};

// Throws InputError if the options cannot make a valid H.264 MP4 (odd or non-positive size, fps <= 0,
// crf outside 0..51, unknown preset); messages say what is allowed.
void check_video_options(const VideoOptions& options);

class VideoEncoder {
 public:
  // Opens the temporary file and the encoder. Throws InputError (bad options) or std::runtime_error.
  VideoEncoder(const std::string& path, const VideoOptions& options);
  ~VideoEncoder();  // removes the temporary file unless finish() succeeded
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Converts (swscale, in the calling thread) and encodes one frame of exactly width_px x height_px.
  void add_frame(const Image& frame);
  // Flushes the encoder, writes the index and renames the temporary file to `path`.
  void finish();
  // Stops and removes the temporary file (also what the destructor does when finish() was not reached).
  void abort();

  int64_t frames_added() const;
  const std::string& temporary_path() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rotorlab
