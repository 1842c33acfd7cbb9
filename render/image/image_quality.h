#pragma once
// Image quality against a supersampled reference (the anti-aliasing modes' measured quality): a box filter
// that turns an N-times larger render into N x N samples per pixel, a mask of the reference's edges, and
// PSNR over a mask. Kept apart from image_compare.h, whose rule is for golden images (what changed), not
// for how close an approximation comes.
#include <vector>

#include "render/image/image.h"

namespace rotorlab {

// Each output pixel is the mean of a factor x factor block of `image` (whose sides must be multiples of
// `factor`, else std::invalid_argument): factor 4 gives 16 samples per pixel on an ordered grid.
Image box_downsample(const Image& image, int factor);

// Pixels where the reference has an edge: the luma (0..255) differs from a 4-neighbour's by more than
// `threshold`, grown by one pixel so both sides of the edge count. Row-major, width x height.
std::vector<bool> edge_mask(const Image& reference, double threshold = 24.0);

// PSNR in dB over R, G, B of the pixels where mask is true (all pixels when mask is empty); +infinity if
// they are identical there, NaN if the mask selects none.
double masked_psnr_db(const Image& a, const Image& b, const std::vector<bool>& mask);

}  // namespace rotorlab
