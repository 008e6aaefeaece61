// libFuzzer entry over the PNG reader (at the file's depth, then expanded to RGBA floats): any
// bytes must give an image or an error message. Headers asking for more than 1 M pixels are
// skipped: the reader refuses only what the machine cannot hold, which is more than the
// fuzzer's memory limit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "image/image_io.h"
#include "image/source_image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size >= 24) {
    auto be32 = [&](size_t at) {
      return (uint64_t(data[at]) << 24) | (uint64_t(data[at + 1]) << 16) |
             (uint64_t(data[at + 2]) << 8) | data[at + 3];
    };
    if (be32(16) * be32(20) > (uint64_t(1) << 20)) return 0;
  }
  static const std::string path = "png_fuzz_input." + std::to_string(::getpid()) + ".png";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  strale::image::SourceImage src;
  (void)strale::image::read_png_source(path, src);
  strale::image::Image img;
  (void)strale::image::read_png(path, img);
  return 0;
}
