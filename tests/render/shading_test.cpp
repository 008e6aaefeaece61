// POV-Ray's lighting terms in closed form, the checker pattern, and the output gamma (checked
// against values POV-Ray 3.7 writes for flat colours).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image/image_io.h"
#include "render/gamma.h"
#include "shading/lighting.h"
#include "shading/pigment.h"

using namespace strale;
using math::Vec3;

TEST(Lighting, DiffuseWithBrilliance) {
  scene::Finish f;
  f.diffuse = 0.6;
  EXPECT_DOUBLE_EQ(shading::diffuse_factor(f, 0.5), 0.3);
  f.brilliance = 3;
  EXPECT_DOUBLE_EQ(shading::diffuse_factor(f, 0.5), 0.6 * 0.125);
  EXPECT_EQ(shading::diffuse_factor(f, -0.2), 0);
}

TEST(Lighting, PhongIsCosineOfMirrorPower) {
  scene::Finish f;
  f.phong = 0.8;
  f.phong_size = 10;
  double a = 20 * std::numbers::pi / 180;
  Vec3 r{0, 1, 0}, l{std::sin(a), std::cos(a), 0};
  EXPECT_NEAR(shading::phong_factor(f, r, l), 0.8 * std::pow(std::cos(a), 10), 1e-14);
  EXPECT_EQ(shading::phong_factor(f, r, {0, -1, 0}), 0);
}

TEST(Lighting, SpecularUsesHalfwayVectorAndInverseRoughness) {
  scene::Finish f;
  f.specular = 1;
  f.roughness = 0.05;
  Vec3 n{0, 1, 0};
  double a = 30 * std::numbers::pi / 180;
  Vec3 eye{-std::sin(a), std::cos(a), 0}, light{std::sin(a), std::cos(a), 0};
  EXPECT_NEAR(shading::specular_factor(f, n, eye, light), 1, 1e-14);  // H = N
  // Light 20 degrees further over: H tilts by 10 degrees.
  double b = 50 * std::numbers::pi / 180;
  Vec3 light2{std::sin(b), std::cos(b), 0};
  EXPECT_NEAR(shading::specular_factor(f, n, eye, light2),
              std::pow(std::cos(10 * std::numbers::pi / 180), 20), 1e-12);
}

TEST(Lighting, MetallicTintsHighlightsTowardPigment) {
  shading::Rgb light{1, 1, 1}, gold{0.85, 0.85, 0.1};
  EXPECT_EQ(shading::highlight_color(0, 0.7, light, gold), light);
  // POV-Ray's empirical curve F(x) = 0.014567225 / (x - 1.12)^2 - 0.011612903, x = angle / 90
  // degrees, is 0 head-on and 1 at grazing light: full tint head-on, the light's colour at grazing.
  EXPECT_NEAR(shading::metallic_fresnel(1), 0, 1e-9);
  EXPECT_NEAR(shading::metallic_fresnel(0), 1, 1e-7);
  double x = 0.5;  // 45 degrees
  EXPECT_NEAR(shading::metallic_fresnel(std::cos(x * std::numbers::pi / 2)),
              0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 1e-12);
  shading::Rgb c = shading::highlight_color(1, 1, light, gold);
  EXPECT_NEAR(c.b, 0.1, 1e-9);
  EXPECT_NEAR(c.r, 0.85, 1e-9);
  shading::Rgb half = shading::highlight_color(0.5, 1, light, gold);
  EXPECT_NEAR(half.b, 1 + 0.5 * (0.1 - 1), 1e-9);
}

TEST(Lighting, ReflectionFalloffAndFresnel) {
  scene::Finish f;
  f.reflection_min = {0.1, 0.1, 0.1};
  f.reflection_max = {0.9, 0.9, 0.9};
  f.reflection_falloff = 2;
  shading::Rgb pig{1, 1, 1};
  EXPECT_NEAR(shading::reflectivity(f, 1, 1, pig).r, 0.1, 1e-14);  // head-on: min
  EXPECT_NEAR(shading::reflectivity(f, 0, 1, pig).r, 0.9, 1e-14);  // grazing: max
  EXPECT_NEAR(shading::reflectivity(f, 0.5, 1, pig).r, 0.1 + 0.8 * 0.25, 1e-14);
  // Normal-incidence Fresnel of glass: ((n - 1) / (n + 1))^2.
  EXPECT_NEAR(shading::fresnel_dielectric(1, 1.5), 0.04, 1e-12);
  EXPECT_NEAR(shading::fresnel_dielectric(0, 1.5), 1, 1e-12);
}

TEST(Checker, ParityOfFlooredCoordinates) {
  EXPECT_EQ(shading::checker_value({0.5, 0.5, 0.5}), 0);
  EXPECT_EQ(shading::checker_value({1.5, 0.5, 0.5}), 1);
  EXPECT_EQ(shading::checker_value({-0.5, 0.5, 0.5}), 1);
  EXPECT_EQ(shading::checker_value({-0.5, -1.5, 0.5}), 1);  // -1 - 2 + 0 = -3: odd
  EXPECT_EQ(shading::checker_value({-0.5, -0.5, 0.5}), 0);
  // The plane y = 0 belongs to the cell above it, also for points a hair below.
  EXPECT_EQ(shading::checker_value({0.5, -1e-12, 0.5}), 0);
}

TEST(Checker, PigmentTransformAndEntries) {
  auto a = std::make_shared<scene::Pigment>();
  a->color = {1, 0, 0};
  auto b = std::make_shared<scene::Pigment>();
  b->color = {0, 0, 1};
  scene::Pigment c;
  c.pattern = scene::PatternKind::Checker;
  c.entries = {a, b};
  c.transform = math::Transform::scale({2, 2, 2});
  shading::Pigment p(&c, {});
  EXPECT_EQ(p.evaluate({1.5, 0.5, 0.5}).r, 1);  // scaled cells: still the first cell
  EXPECT_EQ(p.evaluate({2.5, 0.5, 0.5}).b, 1);
}

namespace {
int encoded(std::optional<double> assumed, double v) {
  render::OutputGamma g(assumed, std::nullopt);
  return image::quantize(float(g.encode(v)), 255);
}
}  // namespace

TEST(Gamma, MatchesPovRay37Output) {
  // Flat colours with ambient 1 rendered by POV-Ray 3.7 to PNG (default File_Gamma = sRGB).
  EXPECT_EQ(encoded(2.2, 0.2), 48);
  EXPECT_EQ(encoded(2.2, 0.05), 5);
  EXPECT_EQ(encoded(2.2, 0.9), 230);
  EXPECT_EQ(encoded(2.2, 0.5), 128);
  EXPECT_EQ(encoded(1.0, 0.2), 124);
  EXPECT_EQ(encoded(1.0, 0.05), 63);
  EXPECT_EQ(encoded(1.0, 0.5), 188);
  EXPECT_EQ(encoded(1.0, 0.9), 243);
  EXPECT_EQ(encoded(std::nullopt, 0.2), 51);  // gamma correction off
  EXPECT_EQ(encoded(std::nullopt, 0.05), 13);
}

TEST(Gamma, DefaultDependsOnVersionDirective) {
  scene::Scene s;
  EXPECT_FALSE(render::working_gamma(s).has_value());  // no #version: off
  s.version_set = true;
  EXPECT_EQ(render::working_gamma(s).value(), 1.0);  // #version 3.7: 1.0
  s.language_version = 3.6;
  EXPECT_FALSE(render::working_gamma(s).has_value());
  s.settings.assumed_gamma = 2.2;
  EXPECT_EQ(render::working_gamma(s).value(), 2.2);
}

TEST(Gamma, TableIsCloseToTheCurve) {
  render::OutputGamma g(2.2, std::nullopt);
  render::OutputGamma::Table t([&](double v) { return g.encode(v); });
  for (int i = 0; i <= 1000; ++i) {
    double v = i / 1000.0;
    EXPECT_NEAR(t(v), g.encode(v), 2e-5) << v;
  }
  EXPECT_EQ(t(2.0), 1.0);
  EXPECT_EQ(t(-1.0), 0.0);
}
