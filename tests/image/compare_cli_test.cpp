#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/compare.h"
#include "image/image_io.h"

using namespace strale::image;
namespace fs = std::filesystem;

namespace {

Image pattern(int w, int h, float shift) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = {float((x * 7 + y * 3) % 16) / 15.0f, float(y) / (h - 1),
                      std::min(1.0f, 0.25f + shift * float(x % 5) / 4.0f), 1.0f};
  return img;
}

// Runs the command and returns its standard output and exit status.
std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[256];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  status = pclose(p);
  return out;
}

fs::path temp_dir() {
  fs::path dir = fs::temp_directory_path() / "strale_compare_cli_test";
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(CompareCli, PrintsTheLibraryMetricsAndWritesThreePanels) {
  const fs::path dir = temp_dir();
  const Image a = pattern(40, 30, 0.0f), b = pattern(40, 30, 0.6f);
  const std::string pa = (dir / "a.png").string(), pb = (dir / "b.png").string();
  const std::string ps = (dir / "sbs.png").string();
  ASSERT_FALSE(write_image(a, pa, {}));
  ASSERT_FALSE(write_image(b, pb, {}));
  Image ra, rb;
  ASSERT_FALSE(read_png(pa, ra));
  ASSERT_FALSE(read_png(pb, rb));

  int status = 0;
  const std::string out = run(std::string(STRALE_COMPARE_EXE) + " " + pa + " " + pb +
                                  " --side-by-side " + ps + " --scale 2",
                              status);
  ASSERT_EQ(status, 0) << out;
  double s = 0, p = 0;
  ASSERT_EQ(std::sscanf(out.c_str(), "ssim %lf psnr %lf", &s, &p), 2) << out;
  EXPECT_NEAR(s, ssim8(ra, rb), 1e-6);
  EXPECT_NEAR(p, psnr(ra, rb), 1e-3);
  EXPECT_LT(s, 1.0);

  Image side;
  ASSERT_FALSE(read_png(ps, side));
  EXPECT_EQ(side.width(), 3 * 80 + 2 * 2);
  EXPECT_EQ(side.height(), 60);
  // The first panel is A doubled, the second B doubled.
  EXPECT_NEAR(side.at(2 * 5 + 1, 2 * 3).r, ra.at(5, 3).r, 1e-6);
  EXPECT_NEAR(side.at(82 + 2 * 5, 2 * 3 + 1).b, rb.at(5, 3).b, 1e-6);
  // The third panel is the difference: black where the images agree (x % 5 == 0).
  const Rgba d = side.at(164 + 0, 0);
  EXPECT_EQ(d.r + d.g + d.b, 0.0f);
}

TEST(CompareCli, IdenticalImagesGiveOneAndInfinity) {
  const fs::path dir = temp_dir();
  const std::string pa = (dir / "same.png").string();
  ASSERT_FALSE(write_image(pattern(16, 16, 0.3f), pa, {}));
  int status = 0;
  const std::string out = run(std::string(STRALE_COMPARE_EXE) + " " + pa + " " + pa, status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(out, "ssim 1.000000 psnr inf\n");
}

TEST(CompareCli, SizeMismatchAndMissingFilesFail) {
  const fs::path dir = temp_dir();
  const std::string pa = (dir / "s1.png").string(), pb = (dir / "s2.png").string();
  ASSERT_FALSE(write_image(pattern(16, 16, 0.0f), pa, {}));
  ASSERT_FALSE(write_image(pattern(20, 16, 0.0f), pb, {}));
  int status = 0;
  run(std::string(STRALE_COMPARE_EXE) + " " + pa + " " + pb + " 2>/dev/null", status);
  EXPECT_NE(status, 0);
  run(std::string(STRALE_COMPARE_EXE) + " " + pa + " " + (dir / "none.png").string() +
          " 2>/dev/null",
      status);
  EXPECT_NE(status, 0);
  run(std::string(STRALE_COMPARE_EXE) + " " + pa + " 2>/dev/null", status);
  EXPECT_NE(status, 0);
}
