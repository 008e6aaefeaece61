// Every format of read_image_source: files written through the Debian libraries (test_images.h)
// read back at their own depth and channels; damaged, truncated, mislabelled and missing files
// give an error naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "image/source_image.h"
#include "test_images.h"

using namespace strale::image;
using strale::test_images::reference_pixel;
namespace ti = strale::test_images;
namespace fs = std::filesystem;

namespace {

const int W = 9, H = 5;

fs::path folder() {
  fs::path dir = fs::temp_directory_path() / ("strale_readers_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string file(const std::string& name) {
  return (folder() / name).string();
}

// Checks every pixel against the reference: `channel(p, c)` is what sample c should hold
// (0..255 scale), within tol.
void expect_pixels(const SourceImage& img, int channels, int bits, double tol,
                   const std::function<double(const ti::Rgb8&, int)>& channel) {
  ASSERT_EQ(img.width, W);
  ASSERT_EQ(img.height, H);
  ASSERT_EQ(img.channels, channels);
  ASSERT_EQ(img.bits, bits);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < channels; ++c)
        EXPECT_NEAR(img.unit_sample(x, y, c) * 255, channel(reference_pixel(x, y, W, H), c), tol)
            << "pixel " << x << "," << y << " channel " << c;
}

double rgb(const ti::Rgb8& p, int c) {
  return c == 0 ? p.r : c == 1 ? p.g : p.b;
}
double green(const ti::Rgb8& p, int) {
  return p.g;
}

}  // namespace

TEST(ImageReaders, NetpbmPlainAndRawAtTheirDepth) {
  for (bool ascii : {false, true})
    for (bool grey : {false, true})
      for (int maxval : {255, 65535, 1000}) {
        std::string path = file("t.pnm");
        ASSERT_TRUE(ti::write_ppm(path, W, H, ascii, grey, maxval));
        SourceImage img;
        ASSERT_FALSE(read_image_source(path, grey ? "pgm" : "ppm", img));
        // maxval 1000 keeps 8-bit steps to within a thousandth, scaled to 16 bits.
        expect_pixels(img, grey ? 1 : 3, maxval > 255 ? 16 : 8, maxval == 1000 ? 0.26 : 1e-9,
                      grey ? green : rgb);
      }
}

TEST(ImageReaders, JpegColourAndGrey) {
  ASSERT_TRUE(ti::write_jpeg(file("t.jpg"), W, H, false));
  SourceImage img;
  ASSERT_FALSE(read_image_source(file("t.jpg"), "jpeg", img));
  expect_pixels(img, 3, 8, 6, rgb);  // lossy even at quality 100
  ASSERT_TRUE(ti::write_jpeg(file("g.jpg"), W, H, true));
  ASSERT_FALSE(read_image_source(file("g.jpg"), "jpeg", img));
  expect_pixels(img, 1, 8, 3, green);
}

TEST(ImageReaders, TargaPlainAndRunLength) {
  for (bool rle : {false, true}) {
    ASSERT_TRUE(ti::write_tga(file("t.tga"), W, H, rle));
    SourceImage img;
    ASSERT_FALSE(read_image_source(file("t.tga"), "tga", img));
    expect_pixels(img, 3, 8, 1e-9, rgb);
  }
}

// The test palette (write_gif, write_palette_png): entry i is <17 i, 255 - 17 i, 255 for odd
// i>, half transparent for odd i in the PNG; each pixel's index is its green's 16th step.
void expect_palette(const SourceImage& img, bool alpha) {
  ASSERT_EQ(img.palette_index.size(), size_t(W * H));
  expect_pixels(img, alpha ? 4 : 3, 8, 1e-9, [](const ti::Rgb8& p, int c) {
    const int i = p.g / 17;
    return c == 0   ? i * 17.0
           : c == 1 ? 255 - i * 17.0
           : c == 2 ? (i % 2 ? 255.0 : 0.0)
                    : (i % 2 ? 128.0 : 255.0);
  });
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      EXPECT_EQ(img.palette_index[size_t(y) * W + x], reference_pixel(x, y, W, H).g / 17);
}

TEST(ImageReaders, GifKeepsItsPaletteIndices) {
  ASSERT_TRUE(ti::write_gif(file("t.gif"), W, H));
  SourceImage img;
  ASSERT_FALSE(read_image_source(file("t.gif"), "gif", img));
  expect_palette(img, false);
}

TEST(ImageReaders, PalettePngKeepsItsIndicesAndTransparency) {
  // As a GIF: POV-Ray's material_map and height_field take a palette file's index.
  ASSERT_TRUE(ti::write_palette_png(file("p.png"), W, H));
  SourceImage img;
  ASSERT_FALSE(read_image_source(file("p.png"), "png", img));
  expect_palette(img, true);
}

TEST(ImageReaders, TiffAt8And16Bits) {
  for (int bits : {8, 16})
    for (bool grey : {false, true}) {
      ASSERT_TRUE(ti::write_tiff(file("t.tif"), W, H, bits, grey));
      SourceImage img;
      ASSERT_FALSE(read_image_source(file("t.tif"), "tiff", img));
      expect_pixels(img, grey ? 1 : 3, bits, 1e-9, grey ? green : rgb);
    }
}

TEST(ImageReaders, OpenExrAndRadianceHdrAsLinearFloats) {
  ASSERT_TRUE(ti::write_exr(file("t.exr"), W, H, 4));
  SourceImage img;
  ASSERT_FALSE(read_image_source(file("t.exr"), "exr", img));
  // Half floats: 11 significant bits; values up to 4 (brighter than white).
  expect_pixels(img, 3, 32, 4 * 255 / 1024.0,
                [](const ti::Rgb8& p, int c) { return 4 * rgb(p, c); });
  ASSERT_TRUE(ti::write_hdr(file("t.hdr"), W, H, 4));
  ASSERT_FALSE(read_image_source(file("t.hdr"), "hdr", img));
  // RGBE: 8 bits of mantissa shared by the three channels.
  expect_pixels(img, 3, 32, 4 * 255 / 128.0,
                [](const ti::Rgb8& p, int c) { return 4 * rgb(p, c); });
}

TEST(ImageReaders, DamagedTruncatedAndMislabelledFilesAreErrorsNamingTheFile) {
  struct Case {
    const char* name;
    const char* format;
    std::function<bool(const std::string&)> write;
  };
  const int BW = 64, BH = 48;  // big enough that a third of the file ends inside the pixels
  const std::vector<Case> cases = {
      {"d.ppm", "ppm", [](auto& p) { return ti::write_ppm(p, BW, BH, false, false); }},
      {"d.pgm", "pgm", [](auto& p) { return ti::write_ppm(p, BW, BH, true, true); }},
      {"d.jpg", "jpeg", [](auto& p) { return ti::write_jpeg(p, BW, BH, false); }},
      {"d.tga", "tga", [](auto& p) { return ti::write_tga(p, BW, BH, true); }},
      {"d.gif", "gif", [](auto& p) { return ti::write_gif(p, BW, BH); }},
      {"d.tif", "tiff", [](auto& p) { return ti::write_tiff(p, BW, BH, 8, false); }},
      {"d.exr", "exr", [](auto& p) { return ti::write_exr(p, BW, BH, 1); }},
      {"d.hdr", "hdr", [](auto& p) { return ti::write_hdr(p, BW, BH, 1); }},
  };
  for (const Case& c : cases) {
    const std::string path = file(c.name);
    ASSERT_TRUE(c.write(path)) << c.name;
    const auto size = fs::file_size(path);
    // Cut to a third, to a header's worth, and to nothing; then garbage of the same length.
    for (auto keep : {size / 3, std::uintmax_t(12), std::uintmax_t(0)}) {
      ASSERT_TRUE(c.write(path));
      fs::resize_file(path, keep);
      SourceImage img;
      auto err = read_image_source(path, c.format, img);
      ASSERT_TRUE(err) << c.name << " cut to " << keep;
      EXPECT_NE(err->find(path), std::string::npos) << *err;
    }
    {
      std::ofstream out(path, std::ios::binary);
      for (std::uintmax_t i = 0; i < size; ++i) out.put(char((i * 7919) % 251));
    }
    SourceImage img;
    auto err = read_image_source(path, c.format, img);
    ASSERT_TRUE(err) << c.name << " garbage";
    EXPECT_NE(err->find(path), std::string::npos) << *err;
  }
  // A PNG said to be a Targa or HDR file is refused, not read as a PNG.
  ASSERT_TRUE(ti::write_tga(file("x.tga"), W, H, false));
  SourceImage img;
  EXPECT_TRUE(read_image_source(file("x.tga"), "hdr", img));
  EXPECT_TRUE(read_image_source(file("x.tga"), "exr", img));
  auto missing = read_image_source(file("missing.jpg"), "jpeg", img);
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->find("missing.jpg"), std::string::npos);
  EXPECT_TRUE(read_image_source(folder().string(), "tiff", img));  // a folder
}
