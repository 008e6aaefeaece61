// Writes an 8-bit RGB image with libpng.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace strale::curve_tool {

// rgb holds width * height * 3 bytes, rows top first. Throws std::runtime_error on failure.
void write_png_rgb8(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgb);

}  // namespace strale::curve_tool
