#pragma once
// RgbaToYuv420: the video's RGBA frames -> yuv420p (BT.709, limited range) by libswscale, converting only
// the rows that changed since the previous frame. With a still camera most of each frame is the kept
// picture (FrameRenderer's damage rectangles) and the HUD's few lines: converting every row was a sixth of
// a whole render's CPU.
//
// The frame is compared with the previous one in tiles of kTileRows rows, by each tile's 128-bit XXH3 hash
// (libxxhash): a last-frame copy would be 8 MB at 1080p, and hashing reads the frame once where comparing
// read it and the copy and wrote the changed tiles back (a tile taken as unchanged though it changed needs
// two different tiles with the same 128-bit hash: odds of 2^-128 per tile and frame).
//
// swscale's 2:1 chroma filter reads a row beyond each pair it averages, so a run of changed rows
// [first, last) moves the rows [first - kReachRows, last + kReachRows); those are converted by a swscale context of the run plus
// kMarginRows on either side, and the rows of the margin beyond the reach get their earlier values back.
// With that margin every row is exactly what a whole-frame conversion gives it (compared byte for byte in
// the tests); rows that did not move keep what the previous conversion wrote, which is the same.
// A frame that changed everywhere (a moving camera) is one run: the whole frame in one call, as before,
// and the kUnhashedFrames after it are converted whole without hashing (a moving camera's frames change
// everywhere; hashing them was a quarter of their conversion's cost); the frame after those is hashed
// and converted whole, and the next compared with it again, so a camera that stops is seen 8 frames later
// at most.
// Runs are converted in multiples of kRunQuantumRows (more rows than changed give the same values), so
// that few run heights occur, and at most kMaxContexts swscale contexts are kept (least recently used
// out): 370 KB each at 1080p, and a 10-minute video meets many heights.
#include <cstdint>
#include <map>
#include <vector>

#include "render/image/image.h"

struct SwsContext;

namespace rotorlab {

class RgbaToYuv420 {
 public:
  static constexpr int kTileRows = 16;
  static constexpr int kReachRows = 2;   // even: a chroma row per two luma rows
  static constexpr int kMarginRows = 4;  // the reach and the two more rows that filter reads
  static constexpr int kRunQuantumRows = 64;
  static constexpr size_t kMaxContexts = 8;
  static constexpr int kUnhashedFrames = 6;
  // swscale's flags: each chroma sample the mean of its 2x2 pixels (SWS_AREA from full-width chroma,
  // SWS_FULL_CHR_H_INP, which swscale computes with SIMD). Twice as fast as SWS_BILINEAR's half-width chroma
  // input (plain C), the same luma, and closer to the picture round trip (RGBA -> yuv420p -> RGBA).
  static int sws_flags();

  RgbaToYuv420(int width_px, int height_px);
  ~RgbaToYuv420();
  RgbaToYuv420(const RgbaToYuv420&) = delete;
  RgbaToYuv420& operator=(const RgbaToYuv420&) = delete;

  // Converts `image` (width x height) into the three planes, which must hold the previous call's result
  // (or anything, on the first call: every row is converted then).
  void convert(const Image& image, uint8_t* const planes[3], const int strides[3]);

  int64_t rows_seen() const { return rows_seen_; }
  int64_t rows_converted() const { return rows_converted_; }
  int64_t tiles_hashed() const { return tiles_hashed_; }

 private:
  SwsContext* context(int height_px);  // cached per run height
  void convert_rows(const Image& image, int first, int last, uint8_t* const planes[3], const int strides[3]);

  int width_px_, height_px_;
  struct TileHash {
    uint64_t low = 0, high = 0;
    bool operator==(const TileHash& o) const { return low == o.low && high == o.high; }
  };
  std::vector<TileHash> tile_hashes_;  // the last frame's, per tile (empty before the first)
  struct Context {
    SwsContext* sws = nullptr;
    int64_t last_use = 0;
  };
  std::map<int, Context> contexts_;  // by run height (with its margins)
  int64_t uses_ = 0;
  std::vector<uint8_t> margins_;   // the margin rows' values, put back after a run's conversion
  int64_t rows_seen_ = 0, rows_converted_ = 0, tiles_hashed_ = 0;
  int unhashed_left_ = 0;  // frames still to convert whole without hashing
};

}  // namespace rotorlab
