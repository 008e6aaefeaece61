// read_image_source: the format keyword chooses the reader.
#include <cstdio>
#include <filesystem>

#include "image/readers/readers.h"
#include "image/source_image.h"
#include "util/memory.h"

namespace strale::image {

namespace readers {

std::optional<std::string> allocate(SourceImage& out, long long width, long long height,
                                    int channels, int bits, const std::string& path) {
  if (width <= 0 || height <= 0) return "'" + path + "' holds an empty image";
  const std::uint64_t need =
      std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(channels) * (bits / 8);
  if (auto msg = util::too_big(need, "the " + std::to_string(width) + "x" + std::to_string(height) +
                                         " image '" + path + "'"))
    return msg;
  out.width = int(width);
  out.height = int(height);
  out.channels = channels;
  out.bits = bits;
  out.data.assign(need, 0);
  out.palette_index.clear();
  return std::nullopt;
}

std::string unreadable(const std::string& path, const char* kind, const std::string& why) {
  std::string s = "'" + path + "' is not a readable " + kind + " file";
  if (!why.empty()) s += " (" + why + ")";
  return s;
}

}  // namespace readers

bool image_format_is_read(const std::string& f) {
  return f == "png" || f == "sys" || f == "jpeg" || f == "tga" || f == "ppm" || f == "pgm" ||
         f == "gif" || f == "tiff" || f == "exr" || f == "hdr";
}

std::optional<std::string> read_image_source(const std::string& path, const std::string& format,
                                             SourceImage& out) {
  // The libraries are given only regular files (a folder or a FIFO would stall or mislead them).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (!std::filesystem::exists(path, ec)) return "cannot open '" + path + "': no such file";
    return "'" + path + "' is not a regular file";
  }
  SourceImage img;
  std::optional<std::string> err;
  if (format == "png" || format == "sys")
    err = read_png_source(path, img);
  else if (format == "jpeg")
    err = readers::read_jpeg(path, img);
  else if (format == "tga")
    err = readers::read_tga(path, img);
  else if (format == "ppm" || format == "pgm")
    err = readers::read_pnm(path, img);
  else if (format == "gif")
    err = readers::read_gif(path, img);
  else if (format == "tiff")
    err = readers::read_tiff(path, img);
  else if (format == "exr")
    err = readers::read_exr(path, img);
  else if (format == "hdr")
    err = readers::read_hdr(path, img);
  else
    return "'" + path + "': " + format + " files are not read by Strale";
  if (err) return err;
  out = std::move(img);
  return std::nullopt;
}

}  // namespace strale::image
