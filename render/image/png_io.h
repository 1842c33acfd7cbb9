#pragma once
// PNG files for frames, stills and golden images (libpng). 8-bit RGBA in, any common PNG out of read_png
// (palette, grey, 16-bit and missing alpha are expanded to 8-bit RGBA).
#include <string>

#include "render/image/image.h"

namespace rotorlab {

// Writes a unique temporary next to PATH (core/atomic_file.h) then renames it to PATH, so a failed or interrupted write never leaves a half PNG at PATH.
// `compression_level` is zlib's 0..9 (1: fast, for video frames; 6: default). Throws std::runtime_error.
void write_png(const std::string& path, const Image& image, int compression_level = 6);

// Throws InputError naming the file if it is missing or not a readable PNG.
Image read_png(const std::string& path);

}  // namespace rotorlab
