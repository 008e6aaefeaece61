// fog, rainbow, sky_sphere, photons, subsurface and light_group land in the description with the
// values written; identifiers copy them; malformed blocks fail where POV-Ray points.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace strale::sdl::test {
namespace {

using math::Vec3;

bool noted(const scene::Scene& s, const std::string& what) {
  for (const auto& u : s.unsupported)
    if (u.rfind(what + " at ", 0) == 0) return true;
  return false;
}

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(Fog, EveryItemIsKept) {
  auto s = parse(
      "fog { fog_type 2 distance 150 color rgbft <0.3, 0.5, 0.2, 0.4, 0.1>\n"
      "      turbulence <0.1, 0.2, 0.3> turb_depth 0.3 octaves 4 omega 0.6 lambda 2.5\n"
      "      fog_offset 25 fog_alt 1.5 up <0, 1, 0> rotate z*90 }\n");
  ASSERT_EQ(s.fogs.size(), 1u);
  const scene::Fog& f = *s.fogs[0];
  EXPECT_EQ(f.fog_type, 2);
  EXPECT_EQ(f.distance, 150);
  EXPECT_EQ(f.color.r, 0.3);
  EXPECT_EQ(f.color.f, 0.4);
  EXPECT_EQ(f.color.t, 0.1);
  EXPECT_EQ(f.turbulence, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(f.turb_depth, 0.3);
  EXPECT_EQ(f.octaves, 4);
  EXPECT_EQ(f.omega, 0.6);
  EXPECT_EQ(f.lambda, 2.5);
  EXPECT_EQ(f.fog_offset, 25);
  EXPECT_EQ(f.fog_alt, 1.5);
  expect_near(f.up, Vec3(-1, 0, 0));  // y turned 90 degrees about z
  expect_near(f.transform.vector(Vec3(1, 0, 0)), Vec3(0, 1, 0));
  EXPECT_EQ(f.where.line, 1);
  EXPECT_TRUE(s.unsupported.empty());  // turbulence is drawn
}

TEST(Fog, DefaultsAreThoseOfTheManual) {
  auto s = parse("fog { distance 10 }\n");
  const scene::Fog& f = *s.fogs.at(0);
  EXPECT_EQ(f.fog_type, 1);
  EXPECT_EQ(f.turb_depth, 0.5);
  EXPECT_EQ(f.octaves, 6);
  EXPECT_EQ(f.omega, 0.5);
  EXPECT_EQ(f.lambda, 2);
  EXPECT_EQ(f.up, Vec3(0, 1, 0));
  EXPECT_TRUE(s.unsupported.empty());  // a plain fog is drawn
}

TEST(Fog, ABareFloatIsTheDistanceWithAWarning) {
  std::string warnings;
  auto s = parse_string("fog { 150 rgb 1 fog_type 3 }\n", "a.pov", options(nullptr, &warnings));
  EXPECT_EQ(s.fogs.at(0)->distance, 150);
  EXPECT_NE(warnings.find("a.pov:1:7: warning: should use the distance keyword"), std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find("a.pov:1:26: warning: unknown fog type 3"), std::string::npos)
      << warnings;
}

TEST(Fog, UpWrittenAfterATransformIsNotTurned) {
  auto s = parse("fog { distance 1 rotate z*90 up <0, 0, 1> }\n");
  EXPECT_EQ(s.fogs.at(0)->up, Vec3(0, 0, 1));
}

TEST(Fog, IdentifierIsCopiedThenChanged) {
  auto s = parse(
      "#declare C = rgb <0.1, 0.2, 0.3>;\n"
      "#declare F = fog { distance 5 C }\n"
      "fog { F fog_type 2 fog_alt 3 }\n"
      "fog { F }\n");
  ASSERT_EQ(s.fogs.size(), 2u);
  EXPECT_EQ(s.fogs[0]->distance, 5);
  EXPECT_EQ(s.fogs[0]->fog_type, 2);
  EXPECT_EQ(s.fogs[0]->fog_alt, 3);
  EXPECT_EQ(s.fogs[0]->color.b, 0.3);
  EXPECT_EQ(s.fogs[1]->fog_type, 1);  // the declared fog itself is unchanged
}

TEST(Fog, ArrayElementsAreIdentifiersToo) {
  auto s = parse(
      "#declare Fs = array[2] { fog { distance 7 }, fog { distance 9 } }\n"
      "fog { Fs[1] fog_alt 2 }\n");
  ASSERT_EQ(s.fogs.size(), 1u);
  EXPECT_EQ(s.fogs[0]->distance, 9);
  EXPECT_EQ(s.fogs[0]->fog_alt, 2);
}

TEST(Fog, Errors) {
  expect_error("fog { distance 5 sphere }", "1:18", "expected a fog item");
  expect_error("fog { distance 5", "1:5", "unclosed");
  expect_error("fog { up 0 }", "1:10", "zero vector");
  expect_error("#declare F = fog { distance 1 }\nsphere { F }", "2:10", "");
}

TEST(Rainbow, EveryItemIsKept) {
  auto s = parse(
      "rainbow { direction <0, 0, 1> angle 42.5 width 5 distance 1.0e7 jitter 0.01\n"
      "  up <0, 1, 0> arc_angle 120 falloff_angle 30\n"
      "  color_map { [0.0 rgbf <1, 0, 0, 0.5>] [1.0 rgbf <0, 0, 1, 0.75>] } }\n");
  ASSERT_EQ(s.rainbows.size(), 1u);
  const scene::Rainbow& r = *s.rainbows[0];
  EXPECT_EQ(r.direction, Vec3(0, 0, 1));
  EXPECT_EQ(r.angle, 42.5);
  EXPECT_EQ(r.width, 5);
  EXPECT_EQ(r.distance, 1e7);
  EXPECT_EQ(r.jitter, 0.01);
  EXPECT_EQ(r.arc_angle, 120);
  EXPECT_EQ(r.falloff_angle, 30);
  ASSERT_EQ(r.color_map.size(), 2u);
  EXPECT_EQ(r.color_map[1].value, 1.0);
  EXPECT_EQ(r.color_map[1].color.b, 1);
  EXPECT_EQ(r.color_map[1].color.f, 0.75);
  EXPECT_TRUE(s.unsupported.empty());  // drawn
}

TEST(Rainbow, IdentifierAndErrors) {
  auto s = parse("#declare R = rainbow { angle 42 width 5 }\nrainbow { R width 6 }\n");
  EXPECT_EQ(s.rainbows.at(0)->angle, 42);
  EXPECT_EQ(s.rainbows.at(0)->width, 6);
  // POV-Ray: "Arc angle is smaller than falloff angle"; rainbows take no transforms.
  expect_error("rainbow { angle 42\n arc_angle 90 falloff_angle 120 }", "2:15",
               "smaller than its falloff_angle");
  expect_error("rainbow { angle 42 rotate x }", "1:20", "expected a rainbow item");
}

TEST(SkySphere, PigmentsEmissionAndTransforms) {
  auto s = parse(
      "sky_sphere { pigment { rgb <1, 0, 0> } pigment { rgbt <0, 0, 1, 0.5> }\n"
      "  emission rgb 0.5 rotate y*90 translate x }\n");
  ASSERT_TRUE(s.sky_sphere);
  EXPECT_EQ(s.sky_sphere->pigments.size(), 2u);
  EXPECT_EQ(s.sky_sphere->pigments[1]->color.t, 0.5);
  EXPECT_EQ(s.sky_sphere->emission.g, 0.5);
  expect_near(s.sky_sphere->transform.vector(Vec3(1, 0, 0)), Vec3(0, 0, -1));
  EXPECT_TRUE(s.unsupported.empty());
}

TEST(SkySphere, TheLastReplacesAndIdentifiersAddLayers) {
  auto s = parse(
      "#declare S = sky_sphere { pigment { rgb 1 } }\n"
      "sky_sphere { pigment { rgb 0.5 } }\n"
      "sky_sphere { S pigment { rgbt <0, 0, 0, 1> } }\n");
  ASSERT_TRUE(s.sky_sphere);
  ASSERT_EQ(s.sky_sphere->pigments.size(), 2u);
  EXPECT_EQ(s.sky_sphere->pigments[0]->color.r, 1);
}

TEST(SkySphere, Errors) {
  // POV-Ray: "Empty sky_sphere statement."
  expect_error("sky_sphere { }", "1:1", "at least one pigment");
  expect_error("sky_sphere { pigment { rgb 1 } finish { } }", "1:32", "expected a sky_sphere item");
}

TEST(Photons, GlobalSettingsItems) {
  auto s = parse(
      "global_settings { photons { count 20000 gather 10, 200 media 100, 2 jitter 0.5\n"
      "  max_trace_level 4 adc_bailout 0.1 autostop 0.5 expand_thresholds 0.1, 30\n"
      "  radius 1, 2, 3, 4 save_file \"a.ph\" load_file \"b.ph\" } }\n");
  ASSERT_TRUE(s.settings.photons);
  const scene::PhotonSettings& p = *s.settings.photons;
  EXPECT_EQ(p.count, 20000);
  EXPECT_EQ(p.spacing, 0);
  EXPECT_EQ(p.gather_min, 10);
  EXPECT_EQ(p.gather_max, 200);
  EXPECT_EQ(p.media_max_steps, 100);
  EXPECT_EQ(p.media_factor, 2);
  EXPECT_EQ(p.jitter, 0.5);
  EXPECT_EQ(p.max_trace_level, 4);
  EXPECT_EQ(p.adc_bailout, 0.1);
  EXPECT_EQ(p.autostop, 0.5);
  EXPECT_EQ(p.expand_increase, 0.1);
  EXPECT_EQ(p.expand_min, 30);
  EXPECT_EQ(p.radius, 1);
  EXPECT_EQ(p.radius_multiplier, 2);
  EXPECT_EQ(p.media_radius, 3);
  EXPECT_EQ(p.media_radius_multiplier, 4);
  EXPECT_EQ(p.save_file, "a.ph");
  EXPECT_EQ(p.load_file, "b.ph");
  EXPECT_TRUE(noted(s, "photons"));
}

TEST(Photons, SpacingAndDefaults) {
  auto s = parse("global_settings { photons { spacing 0.05 } }\n");
  const scene::PhotonSettings& p = *s.settings.photons;
  EXPECT_EQ(p.spacing, 0.05);
  EXPECT_EQ(p.gather_min, 20);
  EXPECT_EQ(p.gather_max, 100);
  EXPECT_EQ(p.jitter, 0.4);
  EXPECT_FALSE(p.max_trace_level);
  EXPECT_EQ(p.expand_min, 40);
}

TEST(Photons, ObjectAndLightBlocks) {
  auto s = parse(
      "#declare B = sphere { 0, 1 photons { target 0.5 refraction on collect off } }\n"
      "object { B photons { reflection on pass_through } radiosity { importance 0.25 } }\n"
      "sphere { 0, 1 photons { target } }\n"
      "light_source { 0, 1 photons { refraction off area_light }\n"
      "  projected_through { sphere { 0, 2 } } }\n");
  const scene::ObjectPhotons& a = *s.objects.at(0)->photons;
  EXPECT_TRUE(a.target);
  EXPECT_EQ(a.spacing_multiplier, 0.5);
  EXPECT_TRUE(a.refraction);  // kept from B
  EXPECT_FALSE(a.collect);    // kept from B
  EXPECT_TRUE(a.reflection);  // added
  EXPECT_TRUE(a.pass_through);
  EXPECT_EQ(s.objects[0]->radiosity_importance, 0.25);
  const scene::ObjectPhotons& b = *s.objects.at(1)->photons;
  EXPECT_EQ(b.spacing_multiplier, 1);
  EXPECT_FALSE(b.refraction);
  EXPECT_TRUE(b.collect);
  const scene::Light& l = s.lights.at(0);
  ASSERT_TRUE(l.photons);
  EXPECT_FALSE(l.photons->refraction);
  EXPECT_TRUE(l.photons->reflection);
  EXPECT_TRUE(l.photons->area_light);
  ASSERT_TRUE(l.projected_through);
  EXPECT_EQ(std::get<scene::Sphere>(l.projected_through->shape).radius, 2);
  EXPECT_EQ(s.stats.finite_objects, 2);  // POV-Ray does not count projected_through objects
  EXPECT_TRUE(noted(s, "object photons"));
  EXPECT_TRUE(noted(s, "light_source photons"));
  EXPECT_TRUE(noted(s, "light_source projected_through"));
}

TEST(Photons, Errors) {
  expect_error("global_settings { photons { spacing 0.1 target } }", "1:41",
               "expected a photons item of global_settings");
  expect_error("sphere { 0, 1 photons { area_light } }", "1:25", "of an object");
  expect_error("light_source { 0, 1 photons { collect off } }", "1:31", "of a light source");
  expect_error("sphere { 0, 1 photons { refraction } }", "1:36", "");  // on/off is required
  expect_error("sphere { 0, 1 radiosity { brightness 2 } }", "1:27", "importance");
  expect_error("light_source { 0, 1 projected_through { light_source { 0, 1 } } }", "1:41",
               "expected an object");
}

TEST(Subsurface, GlobalSettings) {
  auto s = parse("global_settings { subsurface { samples 10, 20 radiosity on } }\n");
  ASSERT_TRUE(s.settings.subsurface);
  EXPECT_EQ(s.settings.subsurface->samples_diffuse, 10);
  EXPECT_EQ(s.settings.subsurface->samples_single, 20);
  EXPECT_TRUE(s.settings.subsurface->radiosity);
  expect_error("global_settings { subsurface { samples 10, 20 count 3 } }", "1:47",
               "subsurface item");
}

TEST(LightGroup, KeepsItsObjectsAndLights) {
  auto s = parse(
      "light_group { light_source { <0, 5, -5> rgb 1 } sphere { 0, 1 } sphere { x*2, 1 }\n"
      "  global_lights translate y }\n");
  ASSERT_EQ(s.objects.size(), 1u);
  const auto& c = std::get<scene::Csg>(s.objects[0]->shape);
  EXPECT_TRUE(c.light_group);
  EXPECT_TRUE(c.global_lights);
  EXPECT_EQ(c.children.size(), 2u);
  ASSERT_EQ(c.lights.size(), 1u);
  EXPECT_EQ(c.lights[0]->location, Vec3(0, 5, -5));
  EXPECT_EQ(s.objects[0]->transform.point(Vec3(0, 0, 0)), Vec3(0, 1, 0));
  EXPECT_TRUE(s.lights.empty());  // they light only the group
}

TEST(LightGroup, ParserStatisticsOfPovRay) {
  // POV-Ray 3.7 printed 5 finite, 1 infinite, 0 light sources for these three groups.
  auto s = parse(
      "light_group { light_source { <0, 5, -5> rgb 1 } sphere { 0, 1 } sphere { <2, 0, 0>, 1 }\n"
      "  global_lights }\n"
      "light_group { light_source { <0, 5, -5> rgb 1 } union { sphere { 0, 1 } plane { y, 0 } } }\n"
      "light_group { sphere { 0, 1 } sphere { <2, 0, 0>, 1 } translate x }\n");
  EXPECT_EQ(s.stats.finite_objects, 5);
  EXPECT_EQ(s.stats.infinite_objects, 1);
  EXPECT_EQ(s.stats.light_sources, 0);
}

TEST(LightGroup, AnObjectAfterATransformIsNotMovedByIt) {
  auto s = parse("light_group { sphere { 0, 1 } translate x sphere { 0, 1 } }\n");
  const auto& c = std::get<scene::Csg>(s.objects.at(0)->shape);
  const scene::Transform& group = s.objects[0]->transform;
  EXPECT_EQ(c.children.at(0)->transform.then(group).point(Vec3(0, 0, 0)), Vec3(1, 0, 0));
  EXPECT_EQ(c.children.at(1)->transform.then(group).point(Vec3(0, 0, 0)), Vec3(0, 0, 0));
}

TEST(LightGroup, Errors) {
  // POV-Ray: "No matching } in 'light_group', pigment found".
  expect_error("light_group { sphere { 0, 1 } pigment { rgb 1 } }", "1:31", "light_group");
  expect_error("light_group { sphere { 0, 1 }", "1:13", "unclosed");
}

}  // namespace
}  // namespace strale::sdl::test
