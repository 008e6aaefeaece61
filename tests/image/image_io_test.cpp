#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/image_io.h"
#include "image/source_image.h"

using namespace strale::image;
namespace fs = std::filesystem;

static Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = {float(x) / (w - 1), float(y) / (h - 1), 0.25f, 1.0f - float(x) / (w - 1)};
  return img;
}

TEST(ImageIo, PngRoundTripAt8And16Bits) {
  fs::path dir = fs::temp_directory_path() / "strale_image_test";
  fs::create_directories(dir);
  Image img = gradient(37, 11);
  for (int bits : {8, 16}) {
    for (bool alpha : {false, true}) {
      std::string path = (dir / ("g" + std::to_string(bits) + (alpha ? "a" : "") + ".png")).string();
      ASSERT_FALSE(write_image(img, path, {FileFormat::Png, bits, alpha}));
      Image back;
      ASSERT_FALSE(read_png(path, back));
      ASSERT_EQ(back.width(), 37);
      ASSERT_EQ(back.height(), 11);
      const float tol = 0.5f / ((1 << bits) - 1) + 1e-6f;
      for (int y = 0; y < 11; ++y)
        for (int x = 0; x < 37; ++x) {
          EXPECT_NEAR(back.at(x, y).r, img.at(x, y).r, tol);
          EXPECT_NEAR(back.at(x, y).g, img.at(x, y).g, tol);
          EXPECT_NEAR(back.at(x, y).b, img.at(x, y).b, tol);
          EXPECT_NEAR(back.at(x, y).a, alpha ? img.at(x, y).a : 1.0f, tol);
        }
    }
  }
  fs::remove_all(dir);
}

TEST(ImageIo, PpmHeaderAndBytes) {
  fs::path path = fs::temp_directory_path() / "strale_image_test.ppm";
  Image img(2, 1);
  img.at(0, 0) = {1, 0, 0.5f, 1};
  img.at(1, 0) = {-1, 2, 0, 1};  // out of range values clamp
  ASSERT_FALSE(write_image(img, path.string(), {FileFormat::Ppm, 8, false}));
  std::ifstream in(path, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(content.substr(0, 11), "P6\n2 1\n255\n");
  ASSERT_EQ(content.size(), 17u);
  EXPECT_EQ((unsigned char)content[11], 255);
  EXPECT_EQ((unsigned char)content[12], 0);
  EXPECT_EQ((unsigned char)content[13], 128);
  EXPECT_EQ((unsigned char)content[14], 0);
  EXPECT_EQ((unsigned char)content[15], 255);
  fs::remove(path);
}

TEST(ImageIo, FailedWriteLeavesNothing) {
  Image img = gradient(4, 4);
  auto err = write_image(img, "/nonexistent-dir/x.png", {});
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("/nonexistent-dir/x.png"), std::string::npos);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/x.png"));
}

TEST(ImageIo, ReadRejectsNonPng) {
  fs::path path = fs::temp_directory_path() / "strale_not_png.png";
  std::ofstream(path) << "hello";
  Image img;
  auto err = read_png(path.string(), img);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("not a readable PNG"), std::string::npos);
  fs::remove(path);
}

#include <cmath>

#include "image/compare.h"

TEST(Compare, PsnrAndSsimOfKnownImages) {
  Image a = gradient(32, 32);
  EXPECT_TRUE(std::isinf(psnr(a, a)));
  EXPECT_NEAR(ssim8(a, a), 1.0, 1e-12);
  // One channel of every pixel off by exactly 4 levels: MSE = 16/3, PSNR = 10 log10(255^2 * 3/16).
  Image b = a;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      float r = quantize(a.at(x, y).r, 255) / 255.0f;
      a.at(x, y).r = r;
      b.at(x, y).r = r < 0.5f ? r + 4 / 255.0f : r - 4 / 255.0f;
    }
  EXPECT_NEAR(psnr(a, b), 10 * std::log10(255.0 * 255.0 * 3 / 16), 1e-9);
  EXPECT_LT(ssim8(a, b), 1.0);
  EXPECT_GT(ssim8(a, b), 0.9);
  Image black(32, 32);
  EXPECT_LT(ssim8(a, black), 0.5);
}

// Image maps keep a file's own depth and channels (issue 12: a 5000x5000 grey map took 1.37 GB
// as RGBA floats): grey stays one byte a pixel, RGBA 16 stays eight.
TEST(ImageIo, SourceImagesKeepTheFilesDepthAndChannels) {
  fs::path dir = fs::temp_directory_path() / "strale_image_source_test";
  fs::create_directories(dir);
  Image img = gradient(37, 11);
  std::string path = (dir / "rgba16.png").string();
  ASSERT_FALSE(write_image(img, path, {FileFormat::Png, 16, true}));
  SourceImage src;
  ASSERT_FALSE(read_png_source(path, src));
  EXPECT_EQ(src.channels, 4);
  EXPECT_EQ(src.bits, 16);
  EXPECT_EQ(src.data.size(), 37u * 11u * 8u);
  EXPECT_EQ(src.sample(36, 0, 0), 65535u);  // red is x / (w - 1)
  EXPECT_EQ(src.sample(36, 0, 3), 0u);      // alpha is 1 - x / (w - 1)
  // A grey PNG (made with Python's zlib): 3x2, 8 bits, one byte a pixel.
  const unsigned char grey[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x02, 0x08, 0x00, 0x00, 0x00,
      0x00, 0xb8, 0x1f, 0x39, 0xc6, 0x00, 0x00, 0x00, 0x10, 0x49, 0x44, 0x41, 0x54, 0x78,
      0xda, 0x63, 0x60, 0x68, 0xf8, 0xcf, 0x20, 0xa0, 0x60, 0x00, 0x00, 0x08, 0xa3, 0x01,
      0xe0, 0x6f, 0x61, 0xe7, 0xd1, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae,
      0x42, 0x60, 0x82,
  };
  path = (dir / "grey.png").string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(grey), sizeof grey);
  ASSERT_FALSE(read_png_source(path, src));
  EXPECT_EQ(src.channels, 1);
  EXPECT_EQ(src.bits, 8);
  EXPECT_EQ(src.data.size(), 6u);
  fs::remove_all(dir);
}

// A header asking for a million by a million pixels is refused before anything is allocated,
// naming the file, the size and the need.
TEST(ImageIo, AnImageBiggerThanTheMachineIsRefusedUpFront) {
  fs::path dir = fs::temp_directory_path() / "strale_image_huge_test";
  fs::create_directories(dir);
  const unsigned char huge[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x0f, 0x42, 0x40, 0x00, 0x0f, 0x42, 0x40, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x79, 0x06, 0x67, 0xa1, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
      0xda, 0x63, 0x60, 0x80, 0x01, 0x00, 0x00, 0x0a, 0x00, 0x01, 0xec, 0x24, 0x03, 0xb9,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
  };
  const std::string path = (dir / "huge.png").string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(huge), sizeof huge);
  SourceImage src;
  auto err = read_png_source(path, src);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("the 1000000x1000000 image '" + path + "' needs 1000.0 GB"),
            std::string::npos) << *err;
  Image img;
  err = read_png(path, img);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("needs 1000.0 GB"), std::string::npos) << *err;
  fs::remove_all(dir);
}
