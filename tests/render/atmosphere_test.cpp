// The sky_sphere and fog as drawn, against closed forms: constant fog blends exp(-d/D) of the
// object with the fog colour, ground fog thins as 1 / (1 + ((h - offset) / alt)^2), the sky is
// its pigment at the ray's direction, layers and filters combine as POV-Ray 3.7 measured, and
// a light group's lights light only its objects.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "image/image.h"
#include "render/atmosphere.h"
#include "render/render.h"
#include "sdl/parse.h"

using namespace strale;
using math::Vec3;

namespace {

// Linear output (assumed_gamma 1, file gamma 1), one sample a pixel.
image::Image render_linear(const std::string& text, int w, int h) {
  sdl::ParseOptions po;
  po.image_width = w;
  po.image_height = h;
  scene::Scene sc = sdl::parse_string("global_settings { assumed_gamma 1 }\n" + text, "a.pov", po);
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  o.threads = 1;
  o.file_gamma = 1.0;
  return render::render(sc, o, nullptr);
}

void expect_rgb(const image::Image& img, int x, int y, double r, double g, double b,
                double tol = 2e-6) {
  const auto& p = img.at(x, y);
  EXPECT_NEAR(p.r, r, tol) << "pixel " << x << "," << y;
  EXPECT_NEAR(p.g, g, tol) << "pixel " << x << "," << y;
  EXPECT_NEAR(p.b, b, tol) << "pixel " << x << "," << y;
}

// Orthographic view along +z from z = -5 onto a self-lit plane at z = 0 (every ray 5 long),
// 4 x 4 units; rows of pixels at known heights.
const char* kFlat =
    "camera { orthographic location <0, 0, -5> direction z right 4*x up 4*y }\n"
    "plane { -z, 0 pigment { rgb <1, 0.5, 0> } finish { ambient 1 diffuse 0 } }\n";

}  // namespace

TEST(Fog, ConstantFogBlendsByExpOfDepth) {
  auto img = render_linear(std::string(kFlat) + "fog { distance 4 rgb <0.2, 0.4, 1> }\n", 4, 4);
  double x = std::exp(-5.0 / 4);
  expect_rgb(img, 1, 2, x * 1 + (1 - x) * 0.2, x * 0.5 + (1 - x) * 0.4, (1 - x) * 1);
}

TEST(Fog, FilterTintsAndTransmitIsAFloor) {
  // POV-Ray 3.7 (measured): x = max(exp(-d/D), t); C = (1-x) F + x ((1-f) + f F) C_object.
  auto img = render_linear(
      std::string(kFlat) + "fog { distance 4 rgbft <0.2, 0.4, 1, 0.5, 0.8> }\n", 4, 4);
  double x = 0.8, f = 0.5;
  expect_rgb(img, 0, 0, (1 - x) * 0.2 + x * ((1 - f) + f * 0.2) * 1,
             (1 - x) * 0.4 + x * ((1 - f) + f * 0.4) * 0.5, (1 - x) * 1);
}

TEST(Fog, TwoFogsMultiplyTheirTransmittances) {
  auto img = render_linear(
      std::string(kFlat) + "fog { distance 4 rgb <0, 0, 1> }\nfog { distance 10 rgb <0, 1, 0> }\n",
      4, 4);
  double a = std::exp(-5.0 / 4), b = std::exp(-5.0 / 10);
  expect_rgb(img, 2, 2, a * b * 1, a * b * 0.5 + (1 - b), (1 - a));
}

TEST(Fog, GroundFogDensityByHeight) {
  // Horizontal rays at heights y: density 1 below fog_offset, 1 / (1 + ((y - o) / alt)^2) above.
  auto img = render_linear(
      std::string(kFlat) + "fog { fog_type 2 fog_offset -1 fog_alt 0.5 distance 2 rgb 0 }\n", 8, 8);
  for (int row = 0; row < 8; ++row) {
    double y = 2 - (row + 0.5) * 0.5;
    double h = y + 1;
    double rho = h <= 0 ? 1 : 1 / (1 + (h / 0.5) * (h / 0.5));
    double x = std::exp(-5 * rho / 2);
    expect_rgb(img, 3, row, x, x * 0.5, 0, 1e-5);
  }
}

TEST(Fog, GroundFogAlongASlantedRayIntegratesTheDensity) {
  // From height 3 down to 0 over a length L: the integral of the density over height,
  // alt * atan(h / alt) above the offset, divided by the height lost per unit length.
  render::FogLayer f;
  f.type = 2;
  f.distance = 3;
  f.offset = 1;
  f.alt = 2;
  math::Ray ray{{0, 3, 0}, normalize(Vec3(4, -3, 0))};
  double depth = 5;  // reaches y = 0
  double above = 2 * (std::atan(2.0 / 2) - std::atan(0.0));
  double below = 1;
  double optical = (above + below) / 0.6;
  EXPECT_NEAR(render::Atmosphere::fog_transmittance(f, ray, depth), std::exp(-optical / 3), 1e-12);
}

TEST(Fog, ARayThatMissesIsFoggedOverPovRaysMissDepth) {
  // POV-Ray 3.7 wrote <0.13533, 0, 0.86467> here: exp(-2), a depth of 2e10.
  auto img = render_linear(
      "camera { location 0 look_at z }\nbackground { rgb <1, 0, 0> }\n"
      "fog { distance 1e10 rgb <0, 0, 1> }\n",
      4, 4);
  expect_rgb(img, 2, 2, 0.13533, 0, 0.86467, 2e-5);
}

TEST(Fog, NoneInsideASolidObjectButInsideAHollowOne) {
  // The camera inside a plane's solid half: POV-Ray draws no fog along its rays.
  auto scene = [](const char* hollow) {
    return std::string(
               "camera { location 0 look_at z }\n"
               "plane { z, 10 pigment { rgb 1 } finish { ambient 1 diffuse 0 } ") +
           hollow + " }\nfog { distance 10 rgb 0 }\n";
  };
  expect_rgb(render_linear(scene(""), 4, 4), 2, 2, 1, 1, 1);
  EXPECT_LT(render_linear(scene("hollow"), 4, 4).at(2, 2).r, 0.5);
}

TEST(Fog, NoneInsideATransparentSolidButAlongAllOfAHollowOne) {
  // A clear box from z = -4 to z = -1 on the 5-unit rays: solid, only 2 units are fogged.
  auto scene = [](const char* hollow) {
    return std::string(kFlat) + "box { <-9, -9, -4>, <9, 9, -1> pigment { rgbt 1 } " + hollow +
           " }\nfog { distance 4 rgb 0 }\n";
  };
  double solid = std::exp(-2.0 / 4), hollow = std::exp(-5.0 / 4);
  expect_rgb(render_linear(scene(""), 4, 4), 1, 1, solid, solid * 0.5, 0, 1e-5);
  expect_rgb(render_linear(scene("hollow"), 4, 4), 1, 1, hollow, hollow * 0.5, 0, 1e-5);
}

TEST(SkySphere, GradientSeenAlongKnownDirections) {
  // gradient y at the unit ray direction: the pixel is dir.y where 0 <= dir.y < 1.
  const int w = 8, h = 8;
  auto img = render_linear(
      "camera { location 0 direction z right x up y }\n"
      "sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } }\n",
      w, h);
  for (int row = 0; row < h / 2; ++row)
    for (int col = 0; col < w; col += 3) {
      Vec3 d = normalize(Vec3((col + 0.5) / w - 0.5, 0.5 - (row + 0.5) / h, 1));
      expect_rgb(img, col, row, d.y, d.y, d.y, 1e-5);
    }
}

TEST(SkySphere, TransformTurnsTheDirectionWithoutNormalising) {
  // POV-Ray evaluates at the inverse-transformed unit direction, not normalised again
  // (measured: scale <1, 2, 1> halves the gradient).
  auto img = render_linear(
      "camera { location 0 direction z right x up y }\n"
      "sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } }\n"
      "  scale <1, 2, 1> translate y }\n",
      2, 2);
  Vec3 d = normalize(Vec3(-0.25, 0.25, 1));
  expect_rgb(img, 0, 0, d.y / 2, d.y / 2, d.y / 2, 1e-5);
}

TEST(SkySphere, LayersFiltersAndEmissionAsPovRay) {
  // Measured with POV-Ray 3.7: top layer (last) over the bottom, unfiltered between layers;
  // the background filtered by the product of the filter colours; emission scales the sky.
  auto img = render_linear(
      "camera { location 0 look_at z }\nbackground { rgb <0.5, 1, 0.25> }\n"
      "sky_sphere { pigment { rgbft <1, 0.5, 0.5, 0.5, 0.2> }\n"
      "  pigment { rgbft <0.2, 0.4, 1, 0.4, 0.3> } emission 0.5 }\n",
      2, 2);
  // The values POV-Ray 3.7 wrote for this scene.
  expect_rgb(img, 1, 1, 0.185, 0.2125, 0.2425, 2e-5);
}

TEST(SkySphere, SeenInAMirror) {
  // A mirror facing the camera shows the sky behind the camera: gradient z there is
  // frac(z) < 0.5, red; straight ahead it would be green.
  auto img = render_linear(
      "camera { location 0 look_at z }\n"
      "plane { -z, -5 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }\n"
      "sky_sphere { pigment { gradient z color_map { [0 rgb <1, 0, 0>] [0.5 rgb <1, 0, 0>]\n"
      "  [0.5 rgb <0, 1, 0>] [1 rgb <0, 1, 0>] } } }\n",
      4, 4);
  expect_rgb(img, 2, 2, 1, 0, 0);
}

namespace {

// A rainbow about +z, 15 to 25 degrees from it, red inside to blue outside, on a 101 x 101
// view of 90 degrees; `extra` adds items.
std::string rainbow_scene(const std::string& filter_transmit, const std::string& extra) {
  return "camera { location 0 direction z right x up y }\n"
         "background { rgb <0.8, 1, 0.6> }\n"
         "rainbow { direction z angle 20 width 10 distance 1e7 " +
         extra + " color_map { [0 rgbft <1, 0.2, 0, " + filter_transmit +
         ">] [1 rgbft <0, 0.2, 1, " + filter_transmit + ">] } }\n";
}

Vec3 pixel_direction(int x, int y) {
  return normalize(Vec3((x + 0.5) / 101 - 0.5, 0.5 - (y + 0.5) / 101, 1));
}

}  // namespace

TEST(Rainbow, BandIndexedByTheAngleToItsDirection) {
  auto img = render_linear(rainbow_scene("0, 0.3", ""), 101, 101);
  int hits = 0;
  for (int x = 50; x < 101; x += 2) {
    Vec3 d = pixel_direction(x, 50);
    double angle = std::acos(d.z) * 180 / std::numbers::pi;
    double index = (angle - 15) / 10;
    if (index < 0.02 || index > 0.98) {  // outside the band: the background only
      if (index < -0.02 || index > 1.02) expect_rgb(img, x, 50, 0.8, 1, 0.6, 1e-5);
      continue;
    }
    ++hits;
    double x_pass = 0.3;  // the transmit floor: the bow is at "infinity"
    double r = 1 - index, b = index;
    expect_rgb(img, x, 50, (1 - x_pass) * r + x_pass * 0.8, (1 - x_pass) * 0.2 + x_pass * 1,
               (1 - x_pass) * b + x_pass * 0.6, 1e-5);
  }
  EXPECT_GE(hits, 3);
}

TEST(Rainbow, FilterAndArcAsPovRayDrewThem) {
  // The values POV-Ray 3.7 wrote at these pixels (16-bit linear output).
  auto img = render_linear(rainbow_scene("0.5, 0.3", ""), 101, 101);
  expect_rgb(img, 50, 13, 0.53863, 0.35599, 0.50762, 3e-5);
  auto arc = render_linear(
      "camera { location 0 direction z right x up y }\nbackground { rgb <0, 1, 0> }\n"
      "rainbow { direction z angle 20 width 10 distance 1e7 arc_angle 120 falloff_angle 60\n"
      "  color_map { [0 rgbft <1, 0, 0, 0.5, 0.3>] [1 rgbft <0, 0, 1, 0.5, 0.3>] } }\n",
      101, 101);
  expect_rgb(arc, 50, 13, 0.34162, 0.195, 0.35837, 3e-5);   // inside falloff_angle / 2
  expect_rgb(arc, 74, 22, 0.24685, 0.37546, 0.2527, 3e-5);  // fading: 40.6 degrees round
  expect_rgb(arc, 13, 50, 0, 1, 0, 1e-6);                   // beyond arc_angle / 2
}

TEST(LightGroup, ItsLightsLightOnlyItsObjects) {
  // POV-Ray 3.7 drew <1, 0, 0> | <0, 0, 1> here, and <1, 0, 1> | <0, 0, 1> with global_lights.
  auto scene = [](const char* global) {
    return std::string(
               "camera { orthographic location <0, 0, -5> direction z right 4*x up 4*y }\n"
               "light_source { <0, 0, -1000> rgb <0, 0, 1> }\n"
               "light_group { light_source { <0, 0, -1000> rgb <1, 0, 0> }\n"
               "  box { <-2, -2, 0>, <-0.1, 2, 1> pigment { rgb 1 } finish { ambient 0 "
               "diffuse 1 } } ") +
           global +
           " }\n"
           "box { <0.1, -2, 0>, <2, 2, 1> pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n";
  };
  auto own = render_linear(scene(""), 4, 4);
  expect_rgb(own, 0, 1, 1, 0, 0, 1e-5);
  expect_rgb(own, 3, 1, 0, 0, 1, 1e-5);
  auto both = render_linear(scene("global_lights"), 4, 4);
  expect_rgb(both, 0, 1, 1, 0, 1, 1e-5);
  expect_rgb(both, 3, 1, 0, 0, 1, 1e-5);
}

TEST(Fog, DimsTheLightOfMediaAttenuatedLightsOnly) {
  // POV-Ray 3.7: a lit plane 10 from the camera, 100 from the light, fog distance 100 gives
  // exp(-0.1), and exp(-0.1) exp(-1) with media_attenuation on (measured 0.9048, 0.33286).
  auto scene = [](const char* attenuation) {
    return std::string("camera { location 0 look_at z }\nlight_source { <0, 0, -90> rgb 1 ") +
           attenuation +
           " }\nplane { -z, -10 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n"
           "fog { distance 100 rgb 0 }\n";
  };
  double cam = std::exp(-0.1), light = std::exp(-1.0);
  // The middle pixel of 5 x 5 looks straight along the axis.
  expect_rgb(render_linear(scene(""), 5, 5), 2, 2, cam, cam, cam, 1e-5);
  expect_rgb(render_linear(scene("media_attenuation on"), 5, 5), 2, 2, cam * light, cam * light,
             cam * light, 1e-5);
}

TEST(Fog, TurbulenceThinsTheFogWithinItsBounds) {
  // POV-Ray's rule: the optical depth w becomes w (1 - k min(1, T turb_depth)) with
  // k = exp(-w / D) and the turbulence T in [0, 1]: between exp(-w/D) and exp(-w (1 - k)/D).
  render::FogLayer f;
  f.distance = 4;
  f.turbulence = {0.7, 0.7, 0.7};
  f.turb_depth = 1;
  double w = 5, k = std::exp(-w / 4);
  int thinner = 0;
  for (int i = 0; i < 50; ++i) {
    math::Ray ray{{0.37 * i, 0.11 * i, 0}, {0, 0, 1}};
    double x = render::Atmosphere::fog_transmittance(f, ray, w);
    EXPECT_GE(x, std::exp(-w / 4) - 1e-12);
    EXPECT_LE(x, std::exp(-w * (1 - k) / 4) + 1e-12);
    Vec3 mid = ray.at(w / 2);
    double t = render::Atmosphere::fog_turbulence(f, {mid.x * 0.7, mid.y * 0.7, mid.z * 0.7});
    EXPECT_NEAR(x, std::exp(-w * (1 - k * std::min(1.0, t)) / 4), 1e-12);
    if (t > 0) ++thinner;
  }
  EXPECT_GT(thinner, 40);
  // A ray that misses is not thinned: k is 0 there.
  math::Ray miss{{0, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(render::Atmosphere::fog_transmittance(f, miss, render::kMissDepth),
            std::exp(-render::kMissDepth / 4));
}
