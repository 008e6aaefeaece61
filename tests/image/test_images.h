// Small images written in every format Strale reads, through the same Debian libraries (or, for
// the text and trivial formats, directly), for the reader tests and the golden scenes.
#pragma once

#include <string>

namespace strale::test_images {

// The reference picture: 8-bit RGB, pixel (x, y) of a w x h image (rows from the top).
struct Rgb8 {
  unsigned char r, g, b;
};
Rgb8 reference_pixel(int x, int y, int w, int h);

// Each writes the w x h reference picture; false on failure. `grey`: the G channel only.
bool write_ppm(const std::string& path, int w, int h, bool ascii, bool grey, int maxval = 255);
bool write_jpeg(const std::string& path, int w, int h, bool grey);
bool write_tga(const std::string& path, int w, int h, bool rle);
bool write_gif(const std::string& path, int w, int h);  // palette: index = pixel's 16 grey steps
// The same palette and indices as a 4-bit palette PNG, the odd entries half transparent (tRNS).
bool write_palette_png(const std::string& path, int w, int h);
bool write_tiff(const std::string& path, int w, int h, int bits, bool grey);
bool write_exr(const std::string& path, int w, int h, float scale);  // linear, times scale
bool write_hdr(const std::string& path, int w, int h, float scale);

}  // namespace strale::test_images
