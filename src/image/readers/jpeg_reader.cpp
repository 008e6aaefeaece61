// JPEG through libjpeg (Debian's libjpeg-turbo): grey stays grey, everything else becomes RGB.
#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>

// jpeglib.h needs size_t and FILE declared before it.
#include <jerror.h>
#include <jpeglib.h>

#include "image/readers/readers.h"

namespace strale::image::readers {

namespace {

// libjpeg reports errors through error_exit, which must not return: jump back to the reader.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_error(j_common_ptr info) {
  auto* e = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}
// Warnings are quiet, except a file that ends early: libjpeg would pad it with grey.
void on_message(j_common_ptr info, int level) {
  if (level < 0 && info->err->msg_code == JWRN_JPEG_EOF) on_error(info);
}

struct CloseFile {
  void operator()(FILE* f) const { std::fclose(f); }
};

}  // namespace

std::optional<std::string> read_jpeg(const std::string& path, SourceImage& out) {
  std::unique_ptr<FILE, CloseFile> f(std::fopen(path.c_str(), "rb"));
  if (!f) return "cannot open '" + path + "': " + std::strerror(errno);
  jpeg_decompress_struct info;
  ErrorManager err;
  info.err = jpeg_std_error(&err.base);
  err.base.error_exit = on_error;
  err.base.emit_message = on_message;
  err.message[0] = 0;
  // Declared before setjmp so a jump leaves them whole.
  SourceImage img;
  std::string refused;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&info);
    return refused.empty() ? unreadable(path, "JPEG", err.message) : refused;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, f.get());
  jpeg_read_header(&info, TRUE);
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    refused = unreadable(path, "JPEG", "CMYK JPEG files are not read");
    std::longjmp(err.jump, 1);
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  if (auto msg =
          allocate(img, info.output_width, info.output_height, info.output_components, 8, path)) {
    refused = *msg;
    std::longjmp(err.jump, 1);
  }
  const std::size_t stride = std::size_t(img.width) * img.channels;
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = img.data.data() + stride * info.output_scanline;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  out = std::move(img);
  return std::nullopt;
}

}  // namespace strale::image::readers
