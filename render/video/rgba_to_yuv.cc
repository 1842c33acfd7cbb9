#include "render/video/rgba_to_yuv.h"

extern "C" {
#include <libswscale/swscale.h>
}
#include <xxhash.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rotorlab {
namespace {

// Rows [first, last) of `plane` (stride bytes apart, `width` bytes each) appended to / taken from `saved`.
void save_rows(const uint8_t* plane, int stride, int width, int first, int last, std::vector<uint8_t>& saved) {
  for (int y = first; y < last; ++y) saved.insert(saved.end(), plane + long(y) * stride, plane + long(y) * stride + width);
}

const uint8_t* restore_rows(uint8_t* plane, int stride, int width, int first, int last, const uint8_t* saved) {
  for (int y = first; y < last; ++y, saved += width) std::memcpy(plane + long(y) * stride, saved, size_t(width));
  return saved;
}

}  // namespace

int RgbaToYuv420::sws_flags() { return SWS_AREA | SWS_FULL_CHR_H_INP; }

RgbaToYuv420::RgbaToYuv420(int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px % 2 != 0 || height_px % 2 != 0) {
    throw std::invalid_argument("RgbaToYuv420: yuv420p needs a positive, even size, not " + std::to_string(width_px) +
                                "x" + std::to_string(height_px));
  }
}

RgbaToYuv420::~RgbaToYuv420() {
  for (auto& [height, c] : contexts_) sws_freeContext(c.sws);
}

SwsContext* RgbaToYuv420::context(int height_px) {
  const auto found = contexts_.find(height_px);
  if (found != contexts_.end()) {
    found->second.last_use = ++uses_;
    return found->second.sws;
  }
  if (contexts_.size() >= kMaxContexts) {
    const auto oldest = std::min_element(contexts_.begin(), contexts_.end(),
                                         [](const auto& a, const auto& b) { return a.second.last_use < b.second.last_use; });
    sws_freeContext(oldest->second.sws);
    contexts_.erase(oldest);
  }
  SwsContext* c = sws_getContext(width_px_, height_px, AV_PIX_FMT_RGBA, width_px_, height_px, AV_PIX_FMT_YUV420P,
                                 sws_flags(), nullptr, nullptr, nullptr);
  if (!c) throw std::runtime_error("cannot create the RGBA to YUV420p converter");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  // Source full-range RGB (1), destination limited-range YUV (0); brightness 0, contrast and saturation 1.0.
  sws_setColorspaceDetails(c, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  contexts_.emplace(height_px, Context{c, ++uses_});
  return c;
}

// The rows moved by a change of rows [first, last) (even) converted, with the rest of the margin as
// context on either side inside the frame; the planes' rows of that context are left as they were.
void RgbaToYuv420::convert_rows(const Image& image, int first, int last, uint8_t* const planes[3],
                                const int strides[3]) {
  last = std::min(height_px_, first + (last - first + kRunQuantumRows - 1) / kRunQuantumRows * kRunQuantumRows);
  const int a = std::max(0, first - kMarginRows), b = std::min(height_px_, last + kMarginRows);
  const int keep_a = std::max(a, first - kReachRows), keep_b = std::min(b, last + kReachRows);
  const int chroma_width = width_px_ / 2;
  margins_.clear();
  for (int p = 0; p < 3; ++p) {
    const int width = p == 0 ? width_px_ : chroma_width, per = p == 0 ? 1 : 2;  // luma rows per plane row
    save_rows(planes[p], strides[p], width, a / per, keep_a / per, margins_);
    save_rows(planes[p], strides[p], width, keep_b / per, b / per, margins_);
  }
  const uint8_t* src[1] = {image.rgba.data() + size_t(a) * size_t(width_px_) * 4};
  const int src_stride[1] = {width_px_ * 4};
  uint8_t* dst[3] = {planes[0] + long(a) * strides[0], planes[1] + long(a / 2) * strides[1],
                     planes[2] + long(a / 2) * strides[2]};
  sws_scale(context(b - a), src, src_stride, 0, b - a, dst, strides);
  const uint8_t* saved = margins_.data();
  for (int p = 0; p < 3; ++p) {
    const int width = p == 0 ? width_px_ : chroma_width, per = p == 0 ? 1 : 2;
    saved = restore_rows(planes[p], strides[p], width, a / per, keep_a / per, saved);
    saved = restore_rows(planes[p], strides[p], width, keep_b / per, b / per, saved);
  }
  rows_converted_ += last - first;
}

void RgbaToYuv420::convert(const Image& image, uint8_t* const planes[3], const int strides[3]) {
  if (image.width != width_px_ || image.height != height_px_) {
    throw std::invalid_argument("RgbaToYuv420: frame is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", not " + std::to_string(width_px_) + "x" +
                                std::to_string(height_px_));
  }
  rows_seen_ += height_px_;
  if (unhashed_left_ > 0) {
    --unhashed_left_;
    convert_rows(image, 0, height_px_, planes, strides);
    tile_hashes_.clear();  // stale: the next hashed frame is converted whole
    return;
  }
  const int tiles = (height_px_ + kTileRows - 1) / kTileRows;
  const bool first_frame = tile_hashes_.empty();
  int changed_tiles = 0;
  if (first_frame) tile_hashes_.resize(size_t(tiles));
  const size_t row_bytes = size_t(width_px_) * 4;
  int run_start = -1;  // first row of the run of changed tiles being gathered
  for (int tile = 0; tile < tiles; ++tile) {
    const int y0 = tile * kTileRows, y1 = std::min(height_px_, y0 + kTileRows);
    const XXH128_hash_t h = XXH3_128bits(&image.rgba[size_t(y0) * row_bytes], size_t(y1 - y0) * row_bytes);
    const TileHash hash{h.low64, h.high64};
    const bool changed = first_frame || !(tile_hashes_[size_t(tile)] == hash);
    tile_hashes_[size_t(tile)] = hash;
    ++tiles_hashed_;
    changed_tiles += changed;
    if (changed) {
      if (run_start < 0) run_start = y0;
    } else if (run_start >= 0) {
      convert_rows(image, run_start, y0, planes, strides);
      run_start = -1;
    }
  }
  if (run_start >= 0) convert_rows(image, run_start, height_px_, planes, strides);
  if (!first_frame && changed_tiles == tiles) unhashed_left_ = kUnhashedFrames;
}

}  // namespace rotorlab
