// Whole-scene regression: renders each scene of manifest.txt with the strale executable and
// compares it with POV-Ray 3.7's render (tests/golden/ref, made by scripts/make-golden.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/compare.h"
#include "image/image_io.h"

namespace fs = std::filesystem;
using namespace strale;

namespace {

struct GoldenCase {
  std::string name, scene, switches;
  int width = 0, height = 0;
  double min_psnr = 0, min_ssim = 0;
};

std::vector<GoldenCase> read_manifest() {
  std::vector<GoldenCase> cases;
  std::ifstream in(std::string(STRALE_SOURCE_DIR) + "/tests/golden/manifest.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    GoldenCase c;
    if (ls >> c.name >> c.scene >> c.width >> c.height >> c.switches >> c.min_psnr >> c.min_ssim) {
      for (char& ch : c.switches)
        if (ch == ',') ch = ' ';
      cases.push_back(c);
    }
  }
  return cases;
}

// gtest prints parameters in failure messages; the name is what a reader needs.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesPovRay) {
  const GoldenCase& c = GetParam();
  const fs::path src = STRALE_SOURCE_DIR;
  const fs::path out_dir = fs::path(STRALE_BINARY_DIR) / "golden-out";
  fs::create_directories(out_dir);
  const fs::path out = out_dir / (c.name + ".png");
  fs::remove(out);
  std::string cmd = std::string("\"") + STRALE_EXE + "\" \"+I" + (src / c.scene).string() +
                    "\" \"+O" + out.string() + "\" +W" + std::to_string(c.width) + " +H" +
                    std::to_string(c.height) + " " + c.switches + " -GD 2>\"" +
                    (out_dir / (c.name + ".log")).string() + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "strale failed: see " << (out_dir / (c.name + ".log"));

  image::Image mine, ref;
  ASSERT_FALSE(image::read_png(out.string(), mine));
  ASSERT_FALSE(image::read_png((src / "tests/golden/ref" / (c.name + ".png")).string(), ref));
  ASSERT_EQ(mine.width(), ref.width());
  ASSERT_EQ(mine.height(), ref.height());
  const double p = image::psnr(mine, ref);
  const double s = image::ssim8(mine, ref);
  // The difference image, for looking at a failure beside the two renders.
  image::write_image(image::difference(mine, ref), (out_dir / (c.name + "-diff.png")).string(), {});
  RecordProperty("psnr", std::to_string(p));
  RecordProperty("ssim", std::to_string(s));
  std::printf("golden %-22s PSNR %6.2f dB  SSIM %.4f\n", c.name.c_str(), p, s);
  EXPECT_GE(p, c.min_psnr) << c.name << ": PSNR too low; compare " << out << " with the reference";
  EXPECT_GE(s, c.min_ssim) << c.name << ": SSIM too low";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(read_manifest()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
