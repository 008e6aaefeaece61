// Subdivision surfaces through the whole renderer: a cube refined three times and put on its limit
// surface renders like the cube refined six times (which is within (1/4)^6 of the limit), and
// closer to it than the same three levels left off the limit.
#include <gtest/gtest.h>

#include "image/compare.h"
#include "render/render.h"
#include "scenes.h"

using namespace strale;
using namespace strale::render::test;
using math::Vec3;

namespace {

scene::SubdivisionSurface cube(int levels, bool limit) {
  scene::SubdivisionSurface s;
  for (int i = 0; i < 8; ++i)
    s.points.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  // Counter-clockwise seen from outside.
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  s.levels = levels;
  s.limit = limit;
  return s;
}

image::Image render_shape(scene::Shape shape) {
  scene::Scene sc;
  sc.settings.assumed_gamma = 1.0;
  sc.camera = look_at_camera({2.2, 2.6, -3.4}, {0, 0, 0}, 40);
  scene::Light l;
  l.location = {-5, 8, -6};
  sc.lights.push_back(l);
  scene::Finish f;
  f.phong = 0.5;
  sc.objects.push_back(object(std::move(shape), texture(solid(1, 0.8, 0.6), &f)));
  render::RenderOptions opt;
  opt.width = 96;
  opt.height = 72;
  opt.threads = 2;
  return render::render(sc, opt, nullptr);
}

TEST(SubdivisionRender, LimitMatchesDeepRefinement) {
  image::Image limit3 = render_shape(cube(3, true));
  image::Image deep = render_shape(cube(6, false));
  image::Image plain3 = render_shape(cube(3, false));
  double p_limit = image::psnr(limit3, deep);
  double p_plain = image::psnr(plain3, deep);
  EXPECT_GE(p_limit, 30.0);
  EXPECT_GT(p_limit, p_plain + 1.5) << "limit " << p_limit << " dB, plain " << p_plain << " dB";
  // Something was drawn: the centre pixel is lit.
  const auto& c = limit3.at(48, 36);
  EXPECT_GT(c.r + c.g + c.b, 0.3);
}

TEST(SubdivisionRender, LoopOnTriangles) {
  scene::SubdivisionSurface s;
  s.points = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
  s.faces = {{0, 1, 3}, {0, 2, 1}, {0, 3, 2}, {1, 2, 3}};
  s.scheme = scene::SubdivisionScheme::Loop;
  s.levels = 3;
  image::Image a = render_shape(s);
  const auto& c = a.at(48, 36);
  EXPECT_GT(c.r + c.g + c.b, 0.3);
  const auto& corner = a.at(0, 0);
  EXPECT_EQ(corner.r + corner.g + corner.b, 0);
}

}  // namespace
