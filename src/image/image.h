// An image buffer: RGBA floats, row 0 at the top, values already in the output (encoded) space
// in [0, 1] unless a writer says otherwise. Writers quantise; the renderer fills it.
#pragma once

#include <cstddef>
#include <vector>

#include "image/populated_allocator.h"

namespace strale::image {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

class Image {
 public:
  Image() = default;
  Image(int width, int height) : width_(width), height_(height), pixels_(size_t(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  Rgba& at(int x, int y) { return pixels_[size_t(y) * width_ + x]; }
  const Rgba& at(int x, int y) const { return pixels_[size_t(y) * width_ + x]; }
  const std::vector<Rgba, PopulatedAllocator<Rgba>>& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgba, PopulatedAllocator<Rgba>> pixels_;
};

}  // namespace strale::image
