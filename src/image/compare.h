// Image comparison metrics for regression tests against reference renders.
#pragma once

#include "image/image.h"

namespace strale::image {

// Peak signal-to-noise ratio over RGB in dB, with 8-bit quantisation of both images first (as
// the PNG files hold them). Identical images give +infinity. Sizes must match.
double psnr(const Image& a, const Image& b);

// Mean structural similarity on luma, over all 8x8 windows (stride 1), with the usual
// constants C1 = (0.01 L)^2, C2 = (0.03 L)^2 for L = 255.
double ssim8(const Image& a, const Image& b);

// |a - b| per channel, scaled by `gain`, for looking at where two renders differ.
Image difference(const Image& a, const Image& b, float gain = 4.0f);

}  // namespace strale::image
