#include "test_images.h"

#include <ImfRgbaFile.h>
#include <gif_lib.h>
#include <png.h>
#include <stb_image_write.h>
#include <tiffio.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <vector>

// jpeglib.h needs size_t and FILE declared before it.
#include <jpeglib.h>

namespace strale::test_images {

Rgb8 reference_pixel(int x, int y, int w, int h) {
  // Red grows to the right, green downwards, blue in a checker: every pixel differs.
  return {static_cast<unsigned char>(w > 1 ? 255 * x / (w - 1) : 0),
          static_cast<unsigned char>(h > 1 ? 255 * y / (h - 1) : 0),
          static_cast<unsigned char>((x + y) % 2 ? 200 : 40)};
}

bool write_ppm(const std::string& path, int w, int h, bool ascii, bool grey, int maxval) {
  std::ofstream out(path, std::ios::binary);
  out << (grey ? (ascii ? "P2" : "P5") : (ascii ? "P3" : "P6")) << "\n# test\n"
      << w << " " << h << "\n"
      << maxval << "\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgb8 p = reference_pixel(x, y, w, h);
      int c[3] = {p.r * maxval / 255, p.g * maxval / 255, p.b * maxval / 255};
      for (int k = grey ? 1 : 0; k < (grey ? 2 : 3); ++k) {
        if (ascii) {
          out << c[k] << (x + 1 == w && k == 2 ? "\n" : " ");
        } else if (maxval > 255) {
          out.put(char(c[k] >> 8)).put(char(c[k] & 255));
        } else {
          out.put(char(c[k]));
        }
      }
    }
  return bool(out);
}

bool write_jpeg(const std::string& path, int w, int h, bool grey) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  jpeg_compress_struct info;
  jpeg_error_mgr err;
  info.err = jpeg_std_error(&err);
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, f);
  info.image_width = unsigned(w);
  info.image_height = unsigned(h);
  info.input_components = grey ? 1 : 3;
  info.in_color_space = grey ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 100, TRUE);
  for (int c = 0; c < info.num_components; ++c)  // no chroma subsampling: keep the checker
    info.comp_info[c].h_samp_factor = info.comp_info[c].v_samp_factor = 1;
  jpeg_start_compress(&info, TRUE);
  std::vector<unsigned char> row(std::size_t(w) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Rgb8 p = reference_pixel(x, y, w, h);
      if (grey) {
        row[x] = p.g;
      } else {
        row[3 * x] = p.r, row[3 * x + 1] = p.g, row[3 * x + 2] = p.b;
      }
    }
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&info, &r, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return std::fclose(f) == 0;
}

static std::vector<unsigned char> rgb_bytes(int w, int h) {
  std::vector<unsigned char> v;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgb8 p = reference_pixel(x, y, w, h);
      v.insert(v.end(), {p.r, p.g, p.b});
    }
  return v;
}

bool write_tga(const std::string& path, int w, int h, bool rle) {
  stbi_write_tga_with_rle = rle ? 1 : 0;
  return stbi_write_tga(path.c_str(), w, h, 3, rgb_bytes(w, h).data()) != 0;
}

bool write_gif(const std::string& path, int w, int h) {
  int err = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &err);
  if (!gif) return false;
  GifColorType colours[16];
  for (int i = 0; i < 16; ++i)
    colours[i] = {GifByteType(i * 17), GifByteType(255 - i * 17), GifByteType(i % 2 ? 255 : 0)};
  ColorMapObject* map = GifMakeMapObject(16, colours);
  bool ok = EGifPutScreenDesc(gif, w, h, 4, 0, map) == GIF_OK &&
            EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_OK;
  std::vector<GifPixelType> row(static_cast<std::size_t>(w));
  for (int y = 0; ok && y < h; ++y) {
    for (int x = 0; x < w; ++x) row[x] = GifPixelType(reference_pixel(x, y, w, h).g / 17);
    ok = EGifPutLine(gif, row.data(), w) == GIF_OK;
  }
  GifFreeMapObject(map);
  return EGifCloseFile(gif, &err) == GIF_OK && ok;
}

bool write_palette_png(const std::string& path, int w, int h) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 4, PNG_COLOR_TYPE_PALETTE,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_color colours[16];
  png_byte alpha[16];
  for (int i = 0; i < 16; ++i) {
    colours[i] = {png_byte(i * 17), png_byte(255 - i * 17), png_byte(i % 2 ? 255 : 0)};
    alpha[i] = png_byte(i % 2 ? 128 : 255);
  }
  png_set_PLTE(png, info, colours, 16);
  png_set_tRNS(png, info, alpha, 16, nullptr);
  png_write_info(png, info);
  png_set_packing(png);
  std::vector<png_byte> row(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) row[std::size_t(x)] = png_byte(reference_pixel(x, y, w, h).g / 17);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

bool write_tiff(const std::string& path, int w, int h, int bits, bool grey) {
  TIFF* t = TIFFOpen(path.c_str(), "w");
  if (!t) return false;
  const int spp = grey ? 1 : 3;
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, spp);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, grey ? PHOTOMETRIC_MINISBLACK : PHOTOMETRIC_RGB);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 1);
  std::vector<unsigned char> row(std::size_t(w) * spp * (bits / 8));
  bool ok = true;
  for (int y = 0; ok && y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Rgb8 p = reference_pixel(x, y, w, h);
      unsigned char c[3] = {p.r, p.g, p.b};
      for (int k = 0; k < spp; ++k) {
        unsigned v = grey ? p.g : c[k];
        std::size_t i = std::size_t(x) * spp + k;
        if (bits == 16) {
          unsigned short s = static_cast<unsigned short>(v * 257);
          std::memcpy(&row[2 * i], &s, 2);
        } else {
          row[i] = static_cast<unsigned char>(v);
        }
      }
    }
    ok = TIFFWriteScanline(t, row.data(), unsigned(y), 0) >= 0;
  }
  TIFFClose(t);
  return ok;
}

bool write_exr(const std::string& path, int w, int h, float scale) {
  try {
    std::vector<Imf::Rgba> px(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Rgb8 p = reference_pixel(x, y, w, h);
        px[std::size_t(y) * w + x] =
            Imf::Rgba(p.r / 255.0f * scale, p.g / 255.0f * scale, p.b / 255.0f * scale, 1);
      }
    Imf::RgbaOutputFile file(path.c_str(), w, h, Imf::WRITE_RGB);
    file.setFrameBuffer(px.data(), 1, std::size_t(w));
    file.writePixels(h);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool write_hdr(const std::string& path, int w, int h, float scale) {
  std::vector<float> v;
  for (unsigned char c : rgb_bytes(w, h)) v.push_back(c / 255.0f * scale);
  return stbi_write_hdr(path.c_str(), w, h, 3, v.data()) != 0;
}

}  // namespace strale::test_images
