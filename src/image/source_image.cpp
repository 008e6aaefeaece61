#include "image/source_image.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "util/memory.h"

namespace strale::image {

namespace {

void on_png_error(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

struct CloseFile {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};

}  // namespace

std::optional<std::string> read_png_source(const std::string& path, SourceImage& out) {
  std::unique_ptr<FILE, CloseFile> f(std::fopen(path.c_str(), "rb"));
  if (!f) return "cannot open '" + path + "': " + std::strerror(errno);
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_png_error, on_png_warning);
  if (!png) return "cannot initialise libpng";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "cannot initialise libpng";
  }
  // Declared before setjmp so a libpng error (a longjmp) leaves them whole.
  SourceImage img;
  std::vector<png_bytep> rows;
  std::string refused;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return "'" + path + "' is not a readable PNG file";
  }
  png_init_io(png, f.get());
  png_read_info(png, info);
  // A palette file is read as its indices (POV-Ray's material_map and height_field take the
  // index) and its colours are looked up here; anything else is expanded by libpng.
  const bool palette = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE;
  if (palette)
    png_set_packing(png);  // 1, 2 and 4-bit indices one to a byte
  else
    png_set_expand(png);  // grey below 8 bits -> 8, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // host order on little-endian
  png_read_update_info(png, info);
  img.width = int(png_get_image_width(png, info));
  img.height = int(png_get_image_height(png, info));
  img.channels = png_get_channels(png, info);
  img.bits = png_get_bit_depth(png, info);
  const std::size_t stride = png_get_rowbytes(png, info);
  if (img.width <= 0 || img.height <= 0 || (img.bits != 8 && img.bits != 16) ||
      stride != std::size_t(img.width) * img.channels * (img.bits / 8)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return "'" + path + "' is not a readable PNG file";
  }
  const std::uint64_t need = std::uint64_t(stride) * std::uint64_t(img.height);
  if (auto msg = util::too_big(need, "the " + std::to_string(img.width) + "x" +
                                         std::to_string(img.height) + " image '" + path + "'")) {
    png_destroy_read_struct(&png, &info, nullptr);
    return *msg;
  }
  img.data.resize(need);
  rows.resize(std::size_t(img.height));
  for (int y = 0; y < img.height; ++y) rows[std::size_t(y)] = img.data.data() + stride * y;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  if (palette) {
    png_colorp colours = nullptr;
    int count = 0;
    png_get_PLTE(png, info, &colours, &count);
    png_bytep alpha = nullptr;
    int alphas = 0;
    png_get_tRNS(png, info, &alpha, &alphas, nullptr);
    img.palette_index = std::move(img.data);
    img.channels = alphas > 0 ? 4 : 3;
    img.data.assign(img.palette_index.size() * std::size_t(img.channels), 0);
    for (std::size_t i = 0; i < img.palette_index.size(); ++i) {
      const int k = img.palette_index[i];
      std::uint8_t* px = img.data.data() + i * std::size_t(img.channels);
      if (k < count) px[0] = colours[k].red, px[1] = colours[k].green, px[2] = colours[k].blue;
      if (img.channels == 4) px[3] = k < alphas ? alpha[k] : 255;
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  out = std::move(img);
  return std::nullopt;
}

}  // namespace strale::image
