// End-to-end renders of small scenes built in C++: closed-form pixels, shadows, reflections,
// determinism across thread counts, sub-regions, statistics, and Ex3 against POV-Ray 3.7.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "image/compare.h"
#include "image/image_io.h"
#include "render/gamma.h"
#include "render/render.h"
#include "render/tracer.h"
#include "scenes.h"
#include "shapes/plane.h"
#include "shapes/sphere.h"

using namespace strale;
using namespace strale::render::test;
using math::Vec3;

namespace {

// Orthographic camera looking along +z at the plane z = 0 from z = -5, 4 x 4 units of view.
scene::Scene flat_scene(double ambient, double diffuse) {
  scene::Scene s;
  s.settings.assumed_gamma = 1.0;
  s.camera.kind = scene::CameraKind::Orthographic;
  s.camera.location = {0, 0, -5};
  s.camera.direction = {0, 0, 1};
  s.camera.right = {4, 0, 0};
  s.camera.up = {0, 4, 0};
  scene::Finish f;
  f.ambient = {ambient, ambient, ambient};
  f.diffuse = diffuse;
  s.objects.push_back(object(scene::Plane{{0, 0, -1}, 0}, texture(solid(1, 1, 1), &f)));
  return s;
}

float encoded(double working, double assumed = 1.0) {
  render::OutputGamma g(assumed, std::nullopt);
  return float(g.encode(working));
}

render::RenderOptions small(int w = 16, int h = 16) {
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  o.threads = 1;
  return o;
}

}  // namespace

TEST(Render, LambertPixelHasClosedForm) {
  scene::Scene s = flat_scene(0, 0.6);
  scene::Light l;
  // Light far away at 60 degrees from the plane normal (-z).
  double a = 60 * std::numbers::pi / 180;
  l.location = Vec3{std::sin(a), 0, -std::cos(a)} * 1e6;
  s.lights.push_back(l);
  image::Image img = render::render(s, small(), nullptr);
  EXPECT_NEAR(img.at(8, 8).r, encoded(0.6 * 0.5), 2e-4);
  EXPECT_NEAR(img.at(0, 15).g, encoded(0.6 * 0.5), 2e-4);
}

TEST(Render, ShadowShadowlessAndNoShadow) {
  scene::Scene s = flat_scene(0.1, 0.6);
  scene::Light l;
  l.location = {0, 0, -1000};
  s.lights.push_back(l);
  // A sphere between the light and the plane's centre, invisible to the camera (no_image).
  auto sphere = std::make_shared<scene::Object>();
  sphere->shape = scene::Sphere{{0, 0, -2}, 0.5};
  sphere->texture = texture(solid(1, 0, 0));
  sphere->no_image = true;  // the camera looks through it, the light does not
  s.objects.push_back(sphere);
  const float lit = encoded(0.1 + 0.6), dark = encoded(0.1);
  {
    image::Image img = render::render(s, small(), nullptr);
    EXPECT_NEAR(img.at(8, 8).r, dark, 2e-4);
    EXPECT_NEAR(img.at(0, 0).r, lit, 2e-4);
  }
  {
    scene::Scene t = s;
    t.lights[0].shadowless = true;
    image::Image img = render::render(t, small(), nullptr);
    EXPECT_NEAR(img.at(8, 8).r, lit, 2e-4);
  }
  {
    scene::Scene t = s;
    auto o = std::make_shared<scene::Object>(*sphere);
    o->no_shadow = true;
    t.objects.back() = o;
    image::Image img = render::render(t, small(), nullptr);
    EXPECT_NEAR(img.at(8, 8).r, lit, 2e-4);
  }
}

TEST(Render, MirrorShowsBackgroundTimesReflection) {
  scene::Scene s = flat_scene(0, 0);
  scene::Finish f;
  f.ambient = {0, 0, 0};
  f.diffuse = 0;
  f.reflection_min = f.reflection_max = {0.5, 0.5, 0.5};
  s.objects[0] = object(scene::Plane{{0, 0, -1}, 0}, texture(solid(1, 1, 1), &f));
  s.background = {0.2, 0.4, 0.8};
  render::RenderStats st;
  image::Image img = render::render(s, small(4, 4), &st);
  EXPECT_NEAR(img.at(1, 1).b, encoded(0.4), 2e-4);
  EXPECT_NEAR(img.at(1, 1).r, encoded(0.1), 2e-4);
  EXPECT_EQ(st.pixels, 16);
  EXPECT_EQ(st.reflected_rays, 16);
  EXPECT_EQ(st.rays, 32);
  EXPECT_EQ(st.max_level_reached, 2);
}

TEST(Render, MaxTraceLevelAndBailoutBoundFacingMirrors) {
  // Camera between two parallel mirrors: every ray bounces until a limit stops it.
  scene::Scene s;
  s.settings.assumed_gamma = 1.0;
  s.camera.location = {0, 0, 0};
  s.camera.direction = {0, 0, 1};
  s.camera.right = {0.01, 0, 0};
  s.camera.up = {0, 0.01, 0};
  scene::Finish f;
  f.reflection_min = f.reflection_max = {1, 1, 1};
  s.objects.push_back(object(scene::Plane{{0, 0, -1}, -1}, texture(solid(1, 1, 1), &f)));
  s.objects.push_back(object(scene::Plane{{0, 0, 1}, -1}, texture(solid(1, 1, 1), &f)));
  s.settings.max_trace_level = 7;
  render::RenderStats st;
  render::render(s, small(2, 2), &st);
  EXPECT_EQ(st.max_level_reached, 7);
  EXPECT_EQ(st.rays, 4 * 7);
  // Reflection 0.5: the weight halves per bounce and falls under 1/255 after 8 bounces.
  scene::Finish half = f;
  half.reflection_min = half.reflection_max = {0.5, 0.5, 0.5};
  s.objects[0] = object(scene::Plane{{0, 0, -1}, -1}, texture(solid(1, 1, 1), &half));
  s.objects[1] = object(scene::Plane{{0, 0, 1}, -1}, texture(solid(1, 1, 1), &half));
  s.settings.max_trace_level = 50;
  render::render(s, small(2, 2), &st);
  EXPECT_EQ(st.max_level_reached, 8);  // 0.5^7 = 1/128 >= 1/255 > 0.5^8
}

TEST(Render, SameImageForAnyThreadCountWithJitteredAntialiasing) {
  scene::Scene s = ex3();
  render::RenderOptions o = small(96, 96);
  o.antialias = true;
  o.aa_threshold = 0.1;
  o.jitter = true;
  image::Image one = render::render(s, o, nullptr);
  for (int t : {2, 3, 5}) {
    o.threads = t;
    image::Image many = render::render(s, o, nullptr);
    ASSERT_EQ(one.pixels().size(), many.pixels().size());
    for (size_t i = 0; i < one.pixels().size(); ++i) {
      ASSERT_EQ(one.pixels()[i].r, many.pixels()[i].r) << "threads " << t << " pixel " << i;
      ASSERT_EQ(one.pixels()[i].g, many.pixels()[i].g);
      ASSERT_EQ(one.pixels()[i].b, many.pixels()[i].b);
    }
  }
}

TEST(Render, SubRegionEqualsTheSameRowsOfTheFullImage) {
  scene::Scene s = ex3();
  render::RenderOptions o = small(64, 48);
  image::Image full = render::render(s, o, nullptr);
  o.first_row = 10;
  o.end_row = 20;
  o.first_col = 5;
  o.end_col = 40;
  render::RenderStats st;
  image::Image part = render::render(s, o, &st);
  EXPECT_EQ(st.pixels, 10 * 35);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      bool in = y >= 10 && y < 20 && x >= 5 && x < 40;
      if (in) {
        ASSERT_EQ(part.at(x, y).r, full.at(x, y).r) << x << "," << y;
      } else {
        ASSERT_EQ(part.at(x, y).a, 0.f);
      }
    }
}

TEST(Render, AntialiasingSmoothsAnEdge) {
  // A white box (ambient 1) covering x < 0.1 in front of a black background.
  scene::Scene s = flat_scene(1, 0);
  s.objects[0] = object(scene::Box{{-10, -10, 0}, {0.1, 10, 1}}, s.objects[0]->texture);
  render::RenderOptions o = small(8, 8);
  image::Image hard = render::render(s, o, nullptr);
  o.antialias = true;
  o.aa_threshold = 0.1;
  o.jitter = false;
  image::Image soft = render::render(s, o, nullptr);
  // Column 4 spans x in [0, 0.5]: of the 3 x 3 sub-samples at x = 1/12, 3/12, 5/12 of a pixel
  // one column (3 samples) is inside; the centre sample (outside) is averaged in: 3 / 10.
  EXPECT_EQ(hard.at(4, 4).r, 0.f);
  EXPECT_NEAR(soft.at(4, 4).r, encoded(0.3), 1e-4);
  EXPECT_NEAR(soft.at(3, 4).r, 1.f, 1e-6);
  EXPECT_EQ(soft.at(6, 4).r, 0.f);  // far from the edge: not supersampled
}

TEST(Render, UnsupportedFeaturesWarnOncePerName) {
  scene::Scene s = flat_scene(1, 0);
  s.unsupported = {"media at a.pov:3:1", "media at a.pov:3:1", "fog at a.pov:9:2"};
  auto o = std::make_shared<scene::Object>();
  o->shape = scene::Unsupported{"isosurface", {}};
  s.objects.push_back(o);
  s.objects.push_back(o);
  std::vector<std::string> warnings;
  render::RenderOptions opt = small(4, 4);
  opt.warning = [&](const std::string& w) { warnings.push_back(w); };
  render::render(s, opt, nullptr);
  EXPECT_EQ(warnings.size(), 3u);
}

TEST(Render, Ex3MatchesPovRayGolden) {
  const std::string ref = std::string(STRALE_SOURCE_DIR) + "/tests/golden/ref/Ex3.png";
  if (!std::filesystem::exists(ref)) GTEST_SKIP() << "no golden image " << ref;
  image::Image golden;
  ASSERT_FALSE(image::read_png(ref, golden).has_value());
  render::RenderOptions o = small(512, 512);
  o.threads = 0;
  image::Image mine = render::render(ex3(), o, nullptr);
  double p = image::psnr(mine, golden), s = image::ssim8(mine, golden);
  RecordProperty("psnr", std::to_string(p));
  EXPECT_GE(p, 40);
  EXPECT_GE(s, 0.99);
}

TEST(Spawn, RaysLeavingASurfaceNeverHitIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double scale : {1e-2, 1.0, 1e3, 1e5}) {
    shapes::Sphere sphere(Vec3{0.3, -0.2, 0.1} * scale, scale);
    shapes::Plane plane({0.2, 1, -0.3}, 0.7 * scale);
    for (int i = 0; i < 2000; ++i) {
      Vec3 o = Vec3{u(rng), u(rng), u(rng)} * (4 * scale);
      Vec3 d = normalize(Vec3{u(rng), u(rng), u(rng)});
      for (const shapes::Shape* s : {static_cast<const shapes::Shape*>(&sphere),
                                     static_cast<const shapes::Shape*>(&plane)}) {
        shapes::Hit h;
        if (!s->intersect({o, d}, shapes::kMinT, math::BBox::kInf, h)) continue;
        Vec3 p = o + d * h.t;
        Vec3 n = dot(h.normal, d) < 0 ? h.normal : -h.normal;  // the side the ray came from
        // Any direction back into that side: reflection-like and toward-light-like.
        Vec3 out = normalize(Vec3{u(rng), u(rng), u(rng)});
        if (dot(out, n) < 0) out = -out;
        double eps = render::spawn_epsilon(p);
        shapes::Hit again;
        bool convex_outside = s == &sphere && dot(h.normal, d) < 0;
        if (convex_outside || s == &plane) {
          EXPECT_FALSE(s->intersect({p + n * eps, out}, eps, math::BBox::kInf, again))
              << "scale " << scale << " t " << again.t;
        }
      }
    }
  }
}
