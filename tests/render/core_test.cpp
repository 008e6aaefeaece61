// The render core against closed forms: refraction between nested interiors (Snell at each
// interface), the penumbra of a disc light, clipped_by and bounded_by, filter and transmit
// above 1, looks_like.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/build.h"
#include "render/tracer.h"
#include "sdl/parse.h"

using namespace strale;
using math::Ray;
using math::Vec3;

namespace {

std::unique_ptr<render::RenderScene> build(const std::string& text) {
  return render::build_scene(sdl::parse_string(text, "core.pov", {}), {});
}

shading::Rgb trace(const render::RenderScene& rs, const Ray& r) {
  render::Tracer tr(rs);
  render::ThreadStats st;
  return tr.trace(r, 1, 1.0, st).color;
}

// A floor at y = -3 whose red channel is (x + 10) / 20: where a ray lands, read from its colour.
const char* kRuler = R"(
global_settings { assumed_gamma 1 max_trace_level 10 }
plane { y, -3 pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } scale 20 translate -10*x }
        finish { ambient 1 diffuse 0 } }
)";

}  // namespace

TEST(NestedInteriors, EachInterfaceRefractsByItsPairOfIndices) {
  // A glass slab (ior 1.5, |y| < 0.5) inside a water slab (ior 1.33, |y| < 1).
  auto rs = build(std::string(kRuler) + R"(
camera { location <0, 5, 0> look_at <0, 0, 0> }
box { <-50, -1, -50>, <50, 1, 50> pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
      interior { ior 1.33 } }
box { <-50, -0.5, -50>, <50, 0.5, 50> pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
      interior { ior 1.5 } }
)");
  const double a0 = 40 * std::numbers::pi / 180;
  Ray ray{{0, 5, 0}, {std::sin(a0), -std::cos(a0), 0}};
  // Snell: 1 sin a0 = 1.33 sin a1 = 1.5 sin a2.
  const double a1 = std::asin(std::sin(a0) / 1.33), a2 = std::asin(std::sin(a0) / 1.5);
  const double x = 4 * std::tan(a0) + 0.5 * std::tan(a1) + 1.0 * std::tan(a2) + 0.5 * std::tan(a1) +
                   2 * std::tan(a0);
  EXPECT_NEAR(trace(*rs, ray).r * 20 - 10, x,
              1e-4);  // each interface moves the ray by its spawn offset
  // Glass straight in vacuum would bend otherwise: the pair matters.
  const double vacuum_pair = std::asin(std::sin(a1) / 1.5);
  EXPECT_GT(std::fabs(std::tan(vacuum_pair) - std::tan(a2)), 0.05);
}

TEST(NestedInteriors, CameraInsideAMediumStartsInIt) {
  // The ray starts inside the water: its first interface is water to glass.
  auto rs = build(std::string(kRuler) + R"(
camera { location <0, 0.8, 0> look_at <0, 0, 0> }
box { <-50, -1, -50>, <50, 1, 50> pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
      interior { ior 1.33 } }
box { <-50, -0.5, -50>, <50, 0.5, 50> pigment { rgbt 1 } finish { ambient 0 diffuse 0 }
      interior { ior 1.5 } }
)");
  const double a1 = 30 * std::numbers::pi / 180;
  Ray ray{{0, 0.8, 0}, {std::sin(a1), -std::cos(a1), 0}};
  const double a2 = std::asin(1.33 * std::sin(a1) / 1.5), a0 = std::asin(1.33 * std::sin(a1));
  const double x = 0.3 * std::tan(a1) + std::tan(a2) + 0.5 * std::tan(a1) + 2 * std::tan(a0);
  EXPECT_NEAR(trace(*rs, ray).r * 20 - 10, x, 1e-4);
}

// Measured with POV-Ray 3.7 (16-bit PNG, File_Gamma 1): a glass ball (ior 1.5) on the axis of a
// red emitting wall behind the camera shows its outer fresnel reflection and, from inside, the
// one off its far side; inside another object (one around the camera or not, with an interior
// of its own or not) the inner one is missing, only reflection's minimum stays there.
TEST(NestedInteriors, FresnelLeavingANestedObject) {
  auto centre = [](const std::string& reflection, const std::string& around) {
    auto rs = build(R"(
global_settings { assumed_gamma 1 max_trace_level 10 }
camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1.5 pigment { rgbf 1 } finish { ambient 0 diffuse 0 reflection { )" +
                    reflection + R"( } } interior { ior 1.5 } }
plane { z, -10 pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
)" + around);
    return trace(*rs, Ray{{0, 0, -5}, {0, 0, 1}}).r;
  };
  const std::string wide = "sphere { 0, 100 hollow pigment { rgbt 1 } }";
  EXPECT_NEAR(centre("0, 1 fresnel", ""), 0.08, 5e-4);
  EXPECT_NEAR(centre("0.1, 1 fresnel", ""), 0.27201, 5e-4);
  EXPECT_NEAR(centre("0, 1 fresnel", wide), 0.03999, 5e-4);
  EXPECT_NEAR(centre("0.1, 1 fresnel", wide), 0.236, 5e-4);
  EXPECT_NEAR(
      centre("0, 1 fresnel", "sphere { 0, 3 hollow pigment { rgbt 1 } interior { ior 1.2 } }"),
      0.01234, 5e-4);
  // Reflection without fresnel is taken inside either way.
  EXPECT_NEAR(centre("0.2", wide), centre("0.2", ""), 1e-12);
}

TEST(Lights, ShadowlessLightsGiveNoHighlights) {
  // Measured: a sphere lit by a shadowless light alone looks the same with phong 0.8 or 0 and
  // with specular 0.8 or 0; its diffuse light is as any light's.
  auto centre = [](const std::string& finish, const std::string& light) {
    auto rs = build(R"(
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
light_source { <0, 0, -5> rgb 1 )" +
                    light + R"( }
sphere { 0, 1.5 pigment { rgb 0.3 } finish { ambient 0 )" +
                    finish + R"( } }
)");
    return trace(*rs, Ray{{0, 0, -5}, {0, 0, 1}}).r;
  };
  const double plain = centre("", "shadowless");
  EXPECT_NEAR(plain, 0.3 * 0.6, 1e-9);  // diffuse 0.6, head-on
  EXPECT_EQ(centre("phong 0.8 phong_size 10", "shadowless"), plain);
  EXPECT_EQ(centre("specular 0.8 roughness 0.05", "shadowless"), plain);
  EXPECT_GT(centre("phong 0.8 phong_size 10", ""),
            plain + 0.5);  // a light with shadows: the highlight
}

TEST(LayeredTextures, ModifiersAfterALayeredTextureChangeItsTopLayer) {
  // Measured: red under a half-clear blue, seen from above under a green sky; a finish written
  // after the layered identifier reflects the sky at 0.5 even when the top is opaque (so it
  // is the top layer's), and a pigment replaces the top layer's.
  auto centre = [](const std::string& top, const std::string& modifier) {
    auto rs = build(R"(
global_settings { assumed_gamma 1 }
camera { location <0, 5, 0> look_at 0 }
sky_sphere { pigment { rgb <0, 1, 0> } }
#declare T = texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
             texture { pigment { )" +
                    top + R"( } finish { ambient 1 diffuse 0 } }
plane { y, 0 texture { T )" +
                    modifier + R"( } }
)");
    return trace(*rs, Ray{{0, 5, 0}, {0, -1, 0}});
  };
  shading::Rgb c = centre("rgbt <0, 0, 1, 0.5>", "finish { reflection 0.5 }");
  EXPECT_NEAR(c.r, 0.5, 1e-9);
  EXPECT_NEAR(c.g, 0.5, 1e-9);
  EXPECT_NEAR(c.b, 0.5, 1e-9);
  c = centre("rgbt <0, 0, 1, 0>", "finish { reflection 0.5 }");
  EXPECT_NEAR(c.r, 0, 1e-9);
  EXPECT_NEAR(c.g, 0.5, 1e-9);
  EXPECT_NEAR(c.b, 1, 1e-9);
  c = centre("rgbt <0, 0, 1, 0.5>", "pigment { rgbt <0, 1, 0, 0.5> }");
  EXPECT_NEAR(c.r, 0.5, 1e-9);
  EXPECT_NEAR(c.g, 0.5, 1e-9);
  EXPECT_NEAR(c.b, 0, 1e-9);
}

TEST(SceneGeometry, OfCoincidentSurfacesTheOneWrittenFirstIsSeen) {
  // Boxes whose tops are flush (advanced/pawns.pov's squares on its board): the first written
  // is seen, whichever the hierarchy meets first, also among many.
  auto seen = [](bool red_first) {
    std::string red =
        "box { <-1, -1, -1>, <1, 0, 1> pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } "
        "}\n";
    std::string pine =
        "box { <-8, -0.5, -8>, <8, 0, 8> pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } "
        "}\n";
    std::string many;
    for (int i = 0; i < 40; ++i) many += "sphere { <" + std::to_string(20 + i) + ", 0, 0>, 0.5 }\n";
    auto rs = build("camera { location <0, 5, 0> look_at 0 }\n" + many +
                    (red_first ? red + pine : pine + red));
    return trace(*rs, Ray{{0.3, 5, 0.2}, {0, -1, 0}});
  };
  EXPECT_EQ(seen(true).r, 1);
  EXPECT_EQ(seen(false).b, 1);
}

TEST(AreaLight, DiscLightPenumbraHasTheWidthOfSimilarTriangles) {
  // A disc light of radius R at height H; an opaque half-plane (x < 0) at height h, unseen by
  // the camera. On the floor the penumbra spans |x| < R h / (H - h).
  const double R = 1, H = 4, h = 1, w = R * h / (H - h);
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
light_source { <0, 4, 0> color 1 area_light <2, 0, 0>, <0, 0, 2>, 33, 33 circular }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
box { <-20, 0.99, -20>, <0, 1, 20> pigment { rgb 1 } no_image }
)");
  auto brightness = [&](double x) { return trace(*rs, Ray{{x, 3, 0}, {0, -1, 0}}).r; };
  // Fully lit past the penumbra: the unoccluded diffuse term from the centre.
  for (double x : {w + 0.05, w + 0.3}) {
    double cos = 4 / std::hypot(x, 4.0);
    EXPECT_NEAR(brightness(x), cos, 1e-9) << x;
  }
  for (double x : {-w - 0.05, -w - 0.4}) EXPECT_EQ(brightness(x), 0) << x;
  double prev = 0;
  for (double x = -w + 0.05; x < w - 0.05; x += 0.05) {
    double b = brightness(x);
    EXPECT_GT(b, 0) << x;
    EXPECT_LT(b, 4 / std::hypot(x, 4.0)) << x;
    EXPECT_GE(b, prev - 1e-12) << x;  // brighter toward the lit side
    prev = b;
  }
  // Half of the disc is visible under the occluder's edge.
  EXPECT_NEAR(brightness(0), 0.5, 0.03);
}

TEST(AreaLight, AdaptiveSamplingAgreesWhereNothingIsHidden) {
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
light_source { <0, 4, 0> color 1 area_light <2, 0, 0>, <0, 0, 2>, 9, 9 adaptive 1 }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
)");
  EXPECT_NEAR(trace(*rs, Ray{{1, 3, 0}, {0, -1, 0}}).r, 4 / std::hypot(1.0, 4.0), 1e-12);
}

TEST(ClippedBy, KeepsOnlyTheSurfaceInsideTheClip) {
  auto rs = build(R"(
sphere { 0, 1 pigment { rgb 1 } clipped_by { plane { y, 0 } } }
)");
  shapes::Hit h;
  // Down through the top: the upper half is cut away, the ray meets the lower half's inside.
  ASSERT_TRUE(rs->geometry.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, 1e30, h));
  EXPECT_NEAR(h.t, 6, 1e-9);
  EXPECT_TRUE(rs->geometry.inside({0, -0.5, 0}));
  EXPECT_FALSE(rs->geometry.inside({0, 0.5, 0}));
}

TEST(ClippedBy, MakesAnUnboundedSurfaceFinite) {
  auto rs = build(R"(
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -1 pigment { rgb 1 }
          clipped_by { box { <-2, -1, -2>, <2, 1, 2> } } }
)");
  EXPECT_EQ(rs->geometry.finite_count(), 1u);
  shapes::Hit h;
  EXPECT_TRUE(rs->geometry.intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, 1e30, h));
  EXPECT_NEAR(h.t, 4, 1e-9);
  EXPECT_FALSE(rs->geometry.intersect(Ray{{-5, 3, 0}, {1, 0, 0}}, 0, 1e30, h));
}

TEST(BoundedBy, RaysMissingTheBoundMissTheObject) {
  auto rs = build(R"(
sphere { 0, 1 pigment { rgb 1 } bounded_by { box { <-1, -1, -1>, <1, 0.5, 1> } } }
)");
  shapes::Hit h;
  EXPECT_TRUE(rs->geometry.intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, 1e30, h));
  EXPECT_FALSE(rs->geometry.intersect(Ray{{-5, 0.8, 0}, {1, 0, 0}}, 0, 1e30, h));
}

TEST(Transparency, TransmitAboveOneAmplifiesAsPovRayDoes) {
  // (1 - f - t) of the surface's own light plus t times what lies behind: 0.5 (1 - 2) + 2 * 0.3.
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
background { rgb 0.3 }
sphere { 0, 1 pigment { rgbt <0.5, 0.5, 0.5, 2> } finish { ambient 1 diffuse 0 } }
)");
  // Two surfaces: in and out of the sphere, each mixing the same way.
  double once = -0.5 + 2 * 0.3, twice = -0.5 + 2 * once;
  EXPECT_NEAR(trace(*rs, Ray{{0, 0, -5}, {0, 0, 1}}).r, twice, 1e-12);
}

TEST(LooksLike, TheBodyStandsAtTheLightAndCastsNoShadow) {
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
light_source { <0, 4, 0> color 1 looks_like { sphere { 0, 0.5 pigment { rgb 1 }
               finish { ambient 1 diffuse 0 } } } }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
)");
  EXPECT_NEAR(trace(*rs, Ray{{0, 10, 0.01}, {0, -1, 0}}).r, 1, 1e-9);  // the body, glowing
  EXPECT_NEAR(trace(*rs, Ray{{0.01, 3, 0}, {0, -1, 0}}).r, 1, 1e-4);   // lit beneath it
}

TEST(InteriorFade, AsPovRayMeasured) {
  // tests/render/pov/fade.pov: a slab of thickness d, fade_distance 1, fade_color <0.2,0.4,0.6>.
  struct Case {
    double power, d, r, g, b;
  } cases[] = {{1, 0.5, 0.730, 0.799, 0.863},    {1, 2, 0.468, 0.597, 0.730},
               {2, 0.5, 0.839, 0.880, 0.922},    {2, 2, 0.361, 0.521, 0.680},
               {1001, 0.5, 0.672, 0.738, 0.815}, {1001, 2, 0.202, 0.301, 0.451}};
  for (const Case& c : cases) {
    render::Interior in;
    in.fade_distance = 1;
    in.fade_power = c.power;
    in.fade_color = {0.2, 0.4, 0.6};
    shading::Rgb f = in.fade(c.d);
    // POV-Ray's values went through 8-bit sRGB: a few thousandths.
    EXPECT_NEAR(f.r, c.r, 0.004) << c.power << " " << c.d;
    EXPECT_NEAR(f.g, c.g, 0.004) << c.power << " " << c.d;
    EXPECT_NEAR(f.b, c.b, 0.004) << c.power << " " << c.d;
  }
}

TEST(Transparency, HighlightsAreNotDimmedByTransparency) {
  // POV-Ray (measured: a clear sphere with phong 1 shows a full highlight): the diffuse part is
  // scaled by 1 - filter - transmit, the highlight is not.
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
light_source { <0, 0, -10> color 1 }
sphere { 0, 1 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0.5 phong 1 } }
)");
  // Straight at the light's mirror point: phong 1 there, diffuse scaled to nothing; the back
  // surface, lit through the clear front, shines as much from inside.
  EXPECT_NEAR(trace(*rs, Ray{{0, 0, -5}, {0, 0, 1}}).r, 2, 1e-9);
}

TEST(Finish, EmissionTakesThePigmentsColour) {
  // POV-Ray 3.7 (measured): emission 1 on rgb <0.3, 0.1, 0.05> shows that colour, not white.
  auto rs = build(R"(
global_settings { assumed_gamma 1 }
sphere { 0, 1 pigment { rgb <0.3, 0.1, 0.05> } finish { ambient 0 diffuse 0 emission 1 } }
)");
  shading::Rgb c = trace(*rs, Ray{{0, 0, -5}, {0, 0, 1}});
  EXPECT_NEAR(c.r, 0.3, 1e-12);
  EXPECT_NEAR(c.g, 0.1, 1e-12);
  EXPECT_NEAR(c.b, 0.05, 1e-12);
}
