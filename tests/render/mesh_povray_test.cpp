// mesh2 and mesh against the real POV-Ray 3.7 (skipped when povray is not installed): the
// notes' egg as a mesh2 written by strale-mesh, beside a mesh { } of flat and smooth triangles
// with per-triangle textures, parsed by Strale's scene language and rendered by both.
#include <gtest/gtest.h>

#include <unistd.h>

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

TEST(MeshPovRay, Mesh2EggMatchesPovRay) {
  if (std::system("command -v povray >/dev/null 2>&1") != 0) GTEST_SKIP() << "povray not installed";
  const fs::path scene = fs::path(STRALE_SOURCE_DIR) / "tests/render/pov/mesh2_egg.pov";
  const fs::path ref =
      fs::temp_directory_path() / ("strale-mesh2-" + std::to_string(getpid()) + ".png");
  const int w = 240, h = 180;
  std::string cmd = "cd '" + scene.parent_path().string() + "' && povray +I'" +
                    scene.filename().string() + "' -D -V -A +W" + std::to_string(w) + " +H" +
                    std::to_string(h) + " +O'" + ref.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  image::Image golden;
  ASSERT_FALSE(image::read_png(ref.string(), golden).has_value());
  fs::remove(ref);
  sdl::ParseOptions po;
  po.image_width = w;
  po.image_height = h;
  scene::Scene sc = sdl::parse_file(scene.string(), po);
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  o.threads = 2;
  image::Image mine = render::render(sc, o, nullptr);
  double p = image::psnr(mine, golden);
  RecordProperty("psnr", std::to_string(p));
  EXPECT_GE(p, 35.0);
  std::printf("mesh2 egg vs POV-Ray 3.7: PSNR %.2f dB, SSIM %.4f\n", p, image::ssim8(mine, golden));
}

}  // namespace
