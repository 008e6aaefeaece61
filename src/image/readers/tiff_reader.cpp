// TIFF through libtiff. Grey and RGB files of 8 or 16 bits in strips are read at their own depth
// and channel count; every other kind (palettes, tiles, planes, YCbCr, 1-bit, ...) through
// libtiff's RGBA conversion at 8 bits.
#include <tiffio.h>

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "image/readers/readers.h"

namespace strale::image::readers {

namespace {

// libtiff's messages for this file go here (first error kept); warnings are quiet.
struct Messages {
  std::string error;
};

int on_error(TIFF*, void* user, const char*, const char* fmt, va_list ap) {
  auto* m = static_cast<Messages*>(user);
  if (m->error.empty()) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    m->error = buf;
  }
  return 1;
}
int on_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

struct CloseTiff {
  void operator()(TIFF* t) const { TIFFClose(t); }
};

}  // namespace

std::optional<std::string> read_tiff(const std::string& path, SourceImage& out) {
  Messages messages;
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, on_error, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(options, on_warning, &messages);
  std::unique_ptr<TIFF, CloseTiff> tif(TIFFOpenExt(path.c_str(), "r", options));
  TIFFOpenOptionsFree(options);
  if (!tif) return unreadable(path, "TIFF", messages.error);
  std::uint32_t width = 0, height = 0;
  std::uint16_t spp = 1, bps = 1, photometric = 0, planar = PLANARCONFIG_CONTIG,
                format = SAMPLEFORMAT_UINT;
  TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &height);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &spp);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bps);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_PLANARCONFIG, &planar);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLEFORMAT, &format);
  if (!TIFFGetField(tif.get(), TIFFTAG_PHOTOMETRIC, &photometric))
    return unreadable(path, "TIFF", "no photometric interpretation");
  SourceImage img;
  const bool grey = photometric == PHOTOMETRIC_MINISBLACK && (spp == 1 || spp == 2);
  const bool rgb = photometric == PHOTOMETRIC_RGB && (spp == 3 || spp == 4);
  if ((grey || rgb) && (bps == 8 || bps == 16) && planar == PLANARCONFIG_CONTIG &&
      format == SAMPLEFORMAT_UINT && !TIFFIsTiled(tif.get())) {
    if (auto msg = allocate(img, width, height, spp, bps, path)) return msg;
    const tmsize_t stride = tmsize_t(width) * spp * (bps / 8);
    if (TIFFScanlineSize(tif.get()) != stride) return unreadable(path, "TIFF", "bad scanline size");
    for (std::uint32_t y = 0; y < height; ++y)
      if (TIFFReadScanline(tif.get(), img.data.data() + stride * y, y, 0) < 0)
        return unreadable(path, "TIFF", messages.error);
    out = std::move(img);
    return std::nullopt;
  }
  char why[1024] = "";
  if (!TIFFRGBAImageOK(tif.get(), why)) return unreadable(path, "TIFF", why);
  std::vector<std::uint32_t> rgba;
  if (auto msg = allocate(img, width, height, 4, 8, path)) return msg;
  rgba.resize(std::size_t(width) * height);
  if (!TIFFReadRGBAImageOriented(tif.get(), width, height, rgba.data(), ORIENTATION_TOPLEFT, 0))
    return unreadable(path, "TIFF", messages.error);
  // Alpha only when the file has extra samples; else three channels.
  std::uint16_t extra = 0;
  std::uint16_t* extra_types = nullptr;
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_EXTRASAMPLES, &extra, &extra_types);
  const int channels = extra > 0 ? 4 : 3;
  img.channels = channels;
  img.data.resize(std::size_t(width) * height * channels);
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    std::uint32_t p = rgba[i];
    std::uint8_t* d = img.data.data() + i * channels;
    d[0] = std::uint8_t(TIFFGetR(p));
    d[1] = std::uint8_t(TIFFGetG(p));
    d[2] = std::uint8_t(TIFFGetB(p));
    if (channels == 4) d[3] = std::uint8_t(TIFFGetA(p));
  }
  out = std::move(img);
  return std::nullopt;
}

}  // namespace strale::image::readers
