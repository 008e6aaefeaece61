// An image as its file stores it: grey, grey + alpha, RGB or RGBA at 8 or 16 bits. Image maps
// keep this rather than float RGBA (16 bytes a pixel): a 5000x5000 grey PNG is 25 MB, not 400.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strale::image {

struct SourceImage {
  int width = 0, height = 0;
  int channels = 0;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bits = 8;      // 8 or 16
  std::vector<std::uint8_t> data;  // rows top to bottom; 16-bit samples in host byte order

  bool has_alpha() const { return channels == 2 || channels == 4; }
  std::uint32_t max_value() const { return bits == 16 ? 65535u : 255u; }
  // Sample c (0-based, < channels) of pixel (x, y).
  std::uint32_t sample(int x, int y, int c) const {
    std::size_t i = (std::size_t(y) * width + x) * channels + c;
    if (bits == 8) return data[i];
    std::uint16_t v;
    __builtin_memcpy(&v, data.data() + 2 * i, 2);
    return v;
  }
};

// Reads a PNG at its own depth and channel count (palettes become RGB or RGBA, grey below 8
// bits becomes 8 bits). An image larger than this machine's memory is refused before anything
// is allocated, with a message naming the file, its size and the need.
std::optional<std::string> read_png_source(const std::string& path, SourceImage& out);

}  // namespace strale::image
