// Image files. Writers write to a temporary name beside the target and rename on success, so a
// failed or interrupted write never leaves a partial file. Errors come back as text.
#pragma once

#include <optional>
#include <string>

#include "image/image.h"

namespace strale::image {

enum class FileFormat { Png, Ppm };

struct WriteOptions {
  FileFormat format = FileFormat::Png;
  int bits = 8;        // 8 or 16 per channel (PNG); PPM writes 8 or 16 too
  bool alpha = false;  // PNG with an alpha channel (POV-Ray's +UA)
  // How the values were encoded, recorded in the PNG's sRGB / gAMA chunks as POV-Ray does:
  // sRGB (POV-Ray 3.7's default File_Gamma) or a plain power-law gamma.
  bool srgb = true;
  double gamma = 2.2;
};

// The temporary file write_image is writing now (it renames it when done), or null: a signal
// handler removes it so an interrupted write leaves nothing behind. Async-signal-safe.
const char* temporary_being_written();

// Returns an error message, or nothing on success. path "-" writes to standard output.
std::optional<std::string> write_image(const Image& img, const std::string& path,
                                       const WriteOptions& opt);

// Reads an 8- or 16-bit PNG (any colour type) into [0, 1] floats; error text on failure.
std::optional<std::string> read_png(const std::string& path, Image& out);

// Quantises one channel the way the writers do (round to nearest, clamp).
inline int quantize(float v, int max_value) {
  if (!(v > 0)) return 0;
  if (v >= 1) return max_value;
  return int(v * max_value + 0.5f);
}

}  // namespace strale::image
