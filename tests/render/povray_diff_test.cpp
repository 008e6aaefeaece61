// Differential tests against the real POV-Ray 3.7: scenes in tests/render/pov are parsed by
// Strale's scene language, rendered by both without anti-aliasing (where Strale aims at the same
// pixels), and compared. Skipped when no povray executable is installed.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/compare.h"
#include "image/image_io.h"
#include "render/render.h"
#include "sdl/parse.h"

using namespace strale;
namespace fs = std::filesystem;

namespace {

bool have_povray() {
  return std::system("command -v povray >/dev/null 2>&1") == 0;
}

// One scratch folder per test process, removed at exit.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("strale-render-test-" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& temp_dir() {
  static TempDir dir;
  return dir.path;
}

// Renders `scene` with POV-Ray into out; returns false when it fails.
bool povray(const fs::path& scene, int w, int h, const std::string& switches, const fs::path& out) {
  std::string cmd = "cd '" + scene.parent_path().string() + "' && povray +I'" +
                    scene.filename().string() + "' -D -V +W" + std::to_string(w) + " +H" +
                    std::to_string(h) + " " + switches + " +O'" + out.string() +
                    "' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0 && fs::exists(out);
}

struct Result {
  double psnr, ssim;
  double max_alpha_error = 0;
};

Result compare(const fs::path& scene, int w, int h, const std::string& pov_switches,
               const render::RenderOptions& base) {
  fs::path ref = temp_dir() / (scene.stem().string() + ".png");
  EXPECT_TRUE(povray(scene, w, h, pov_switches, ref)) << scene;
  image::Image golden;
  EXPECT_FALSE(image::read_png(ref.string(), golden).has_value());
  sdl::ParseOptions po;
  po.image_width = w;
  po.image_height = h;
  scene::Scene sc = sdl::parse_file(scene.string(), po);
  render::RenderOptions o = base;
  o.width = w;
  o.height = h;
  image::Image mine = render::render(sc, o, nullptr);
  Result r{image::psnr(mine, golden), image::ssim8(mine, golden)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      r.max_alpha_error =
          std::max(r.max_alpha_error, double(std::fabs(mine.at(x, y).a - golden.at(x, y).a)));
  return r;
}

const fs::path kDir = fs::path(STRALE_SOURCE_DIR) / "tests/render/pov";

}  // namespace

class PovRayDifferential : public ::testing::TestWithParam<std::string> {};

TEST_P(PovRayDifferential, SamePicturesWithoutAntialiasing) {
  if (!have_povray()) GTEST_SKIP() << "povray not installed";
  Result r = compare(kDir / (GetParam() + ".pov"), 200, 150, "-A", {});
  RecordProperty("psnr", std::to_string(r.psnr));
  EXPECT_GE(r.psnr, 50) << GetParam();
  EXPECT_GE(r.ssim, 0.999) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, PovRayDifferential,
                         ::testing::Values("csg_ops", "primitives", "finishes", "transparency",
                                           "spot_parallel_ortho", "gamma_default_off",
                                           "texture_transforms"));

TEST(PovRayDifferentialEx3, ParsedEx3WithoutAntialiasing) {
  if (!have_povray()) GTEST_SKIP() << "povray not installed";
  Result r = compare(fs::path(STRALE_SOURCE_DIR) / "examples/Ex3.pov", 512, 512, "-A", {});
  EXPECT_GE(r.psnr, 40);
  EXPECT_GE(r.ssim, 0.99);
}

TEST(PovRayDifferentialEx3, AntialiasingMethod1WithoutJitter) {
  // With jitter both renderers draw their own random sub-sample positions; without it the
  // adaptive decisions and the 3 x 3 grid can be compared.
  if (!have_povray()) GTEST_SKIP() << "povray not installed";
  render::RenderOptions o;
  o.antialias = true;
  o.aa_threshold = 0.3;
  o.jitter = false;
  Result r = compare(fs::path(STRALE_SOURCE_DIR) / "examples/Ex3.pov", 256, 256, "+A0.3 -J", o);
  EXPECT_GE(r.psnr, 45);
  EXPECT_GE(r.ssim, 0.998);
}

TEST(PovRayDifferentialAlpha, TransparentBackgroundAndStraightAlpha) {
  if (!have_povray()) GTEST_SKIP() << "povray not installed";
  render::RenderOptions o;
  o.output_alpha = true;
  Result r = compare(kDir / "alpha_background.pov", 64, 48, "-A +UA", o);
  EXPECT_GE(r.psnr, 50);
  EXPECT_LE(r.max_alpha_error, 1.5 / 255);
}
