#include "image/image_io.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <csetjmp>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "image/source_image.h"
#include "util/memory.h"

namespace strale::image {
namespace {

// Serialises the image into the bytes of one row at a time; 16-bit samples are big-endian as
// both PNG and PPM require.
void pack_row(const Image& img, int y, int channels, int bits, std::vector<unsigned char>& row) {
  const int max_value = bits == 16 ? 65535 : 255;
  const int bytes = bits == 16 ? 2 : 1;
  row.resize(size_t(img.width()) * channels * bytes);
  unsigned char* out = row.data();
  for (int x = 0; x < img.width(); ++x) {
    const Rgba& p = img.at(x, y);
    const float c[4] = {p.r, p.g, p.b, p.a};
    for (int k = 0; k < channels; ++k) {
      int v = quantize(c[k], max_value);
      if (bytes == 2) {
        *out++ = static_cast<unsigned char>(v >> 8);
        *out++ = static_cast<unsigned char>(v & 0xff);
      } else {
        *out++ = static_cast<unsigned char>(v);
      }
    }
  }
}

// libpng prints to stderr by default; Strale reports its own messages instead.
void png_error_quiet(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void png_warning_quiet(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};

std::optional<std::string> write_png_stream(const Image& img, FILE* f, const WriteOptions& opt) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_quiet, png_warning_quiet);
  if (!png) return "cannot initialise libpng";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "cannot initialise libpng";
  }
  std::vector<unsigned char> row;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "libpng failed while writing";
  }
  png_init_io(png, f);
  const int channels = opt.alpha ? 4 : 3;
  png_set_IHDR(png, info, img.width(), img.height(), opt.bits,
               opt.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (opt.srgb)
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  else if (opt.gamma > 0)
    png_set_gAMA(png, info, 1.0 / opt.gamma);
  png_write_info(png, info);
  for (int y = 0; y < img.height(); ++y) {
    pack_row(img, y, channels, opt.bits, row);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::nullopt;
}

std::optional<std::string> write_ppm_stream(const Image& img, FILE* f, const WriteOptions& opt) {
  const int bits = opt.bits == 16 ? 16 : 8;
  std::fprintf(f, "P6\n%d %d\n%d\n", img.width(), img.height(), bits == 16 ? 65535 : 255);
  std::vector<unsigned char> row;
  for (int y = 0; y < img.height(); ++y) {
    pack_row(img, y, 3, bits, row);
    if (std::fwrite(row.data(), 1, row.size(), f) != row.size()) return "short write";
  }
  return std::nullopt;
}

std::optional<std::string> write_stream(const Image& img, FILE* f, const WriteOptions& opt) {
  if (opt.bits != 8 && opt.bits != 16) return "bit depth must be 8 or 16";
  return opt.format == FileFormat::Png ? write_png_stream(img, f, opt)
                                       : write_ppm_stream(img, f, opt);
}

// The temporary file being written, for a signal handler: a fixed buffer (no allocation to
// read it) and a flag set only while the name is whole.
char pending_name[4096];
volatile std::sig_atomic_t pending = 0;

// Marks `tmp` as being written for as long as it lives; names too long to keep are not marked.
struct PendingTemporary {
  explicit PendingTemporary(const std::string& tmp) {
    if (tmp.size() >= sizeof pending_name) return;
    std::memcpy(pending_name, tmp.c_str(), tmp.size() + 1);
    pending = 1;
  }
  ~PendingTemporary() { pending = 0; }
};

}  // namespace

const char* temporary_being_written() { return pending ? pending_name : nullptr; }

std::optional<std::string> write_image(const Image& img, const std::string& path,
                                       const WriteOptions& opt) {
  if (img.width() <= 0 || img.height() <= 0) return "image has no pixels";
  if (path == "-") {
    auto err = write_stream(img, stdout, opt);
    std::fflush(stdout);
    return err;
  }
  // A temporary name in the same folder, so the final rename is atomic.
  std::string tmp = path + ".tmp" + std::to_string(::getpid());
  PendingTemporary mark(tmp);
  {
    std::unique_ptr<FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
    if (!f) return "cannot write '" + path + "': " + std::strerror(errno);
    auto err = write_stream(img, f.get(), opt);
    if (!err && std::fflush(f.get()) != 0) err = std::string("write failed: ") + std::strerror(errno);
    if (err) {
      f.reset();
      std::remove(tmp.c_str());
      return "cannot write '" + path + "': " + *err;
    }
    if (std::fclose(f.release()) != 0) {
      std::remove(tmp.c_str());
      return "cannot write '" + path + "': " + std::strerror(errno);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return "cannot write '" + path + "': " + ec.message();
  }
  return std::nullopt;
}

std::optional<std::string> read_png(const std::string& path, Image& out) {
  SourceImage src;
  if (auto err = read_png_source(path, src)) return err;
  const std::uint64_t need = std::uint64_t(src.width) * std::uint64_t(src.height) * sizeof(Rgba);
  if (auto msg = util::too_big(need, "the " + std::to_string(src.width) + "x" +
                                         std::to_string(src.height) + " image '" + path +
                                         "' as RGBA floats"))
    return msg;
  out = Image(src.width, src.height);
  const float scale = 1.0f / float(src.max_value());
  const bool grey = src.channels < 3;
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      float r = float(src.sample(x, y, 0)) * scale;
      float g = grey ? r : float(src.sample(x, y, 1)) * scale;
      float b = grey ? r : float(src.sample(x, y, 2)) * scale;
      float a = src.has_alpha() ? float(src.sample(x, y, src.channels - 1)) * scale : 1.0f;
      out.at(x, y) = {r, g, b, a};
    }
  return std::nullopt;
}

}  // namespace strale::image
