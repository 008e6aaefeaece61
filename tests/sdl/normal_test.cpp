// normal { }: patterns with their amount, bump_map, normal_map, slope_map, identifiers and the
// places a normal may be written (texture, object, #default, camera, blob component).
#include <gtest/gtest.h>

#include "render/build.h"
#include "sdl/parse.h"
#include "test_util.h"

namespace strale::sdl::test {
namespace {

using scene::PatternKind;

const scene::Normal& normal_of(const scene::Scene& s, size_t i = 0) {
  return *s.objects.at(i)->texture->normal;
}

TEST(Normal, PatternAmountAndModifiers) {
  auto s = parse(
      "sphere { 0, 1 texture { normal { bumps 0.4 scale 2 turbulence 0.3 accuracy 0.01 "
      "no_bump_scale } } }\n");
  const auto& n = normal_of(s);
  EXPECT_EQ(n.pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(n.amount, 0.4);
  EXPECT_DOUBLE_EQ(n.accuracy, 0.01);
  EXPECT_TRUE(n.no_bump_scale);
  EXPECT_EQ(n.turbulence, scene::Vec3(0.3, 0.3, 0.3));
  EXPECT_EQ(n.transform.point({1, 1, 1}), scene::Vec3(2, 2, 2));
  EXPECT_EQ(n.where.line, 1);
}

TEST(Normal, DefaultsAreThoseOfPovRay) {
  auto s = parse("sphere { 0, 1 normal { dents } }\n");
  const auto& n = normal_of(s);
  EXPECT_EQ(n.pattern, PatternKind::Dents);
  EXPECT_DOUBLE_EQ(n.amount, 0.5);
  EXPECT_DOUBLE_EQ(n.accuracy, 0.02);
  EXPECT_FALSE(n.no_bump_scale);
}

TEST(Normal, BumpSizeAndNormalOnlyPatterns) {
  auto s = parse(
      "sphere { 0, 1 normal { ripples bump_size 0.7 frequency 3 phase 0.5 } }\n"
      "sphere { 0, 1 normal { facets coords 0.5 } }\n"
      "sphere { 0, 1 normal { facets size 0.2 } }\n"
      "sphere { 0, 1 normal { quilted 0.6 control0 0.2 control1 0.9 } }\n"
      "sphere { 0, 1 normal { waves } }\n"
      "sphere { 0, 1 normal { wrinkles 1.5 } }\n");
  EXPECT_EQ(normal_of(s, 0).pattern, PatternKind::Ripples);
  EXPECT_DOUBLE_EQ(normal_of(s, 0).amount, 0.7);
  EXPECT_DOUBLE_EQ(normal_of(s, 0).frequency, 3);
  EXPECT_DOUBLE_EQ(normal_of(s, 0).phase, 0.5);
  EXPECT_EQ(normal_of(s, 1).pattern, PatternKind::Facets);
  EXPECT_DOUBLE_EQ(normal_of(s, 1).params.facets_coords, 0.5);
  EXPECT_DOUBLE_EQ(normal_of(s, 2).params.facets_size, 0.2);
  EXPECT_EQ(normal_of(s, 3).pattern, PatternKind::Quilted);
  EXPECT_DOUBLE_EQ(normal_of(s, 3).amount, 0.6);
  EXPECT_DOUBLE_EQ(normal_of(s, 3).params.control0, 0.2);
  EXPECT_DOUBLE_EQ(normal_of(s, 3).params.control1, 0.9);
  EXPECT_EQ(normal_of(s, 4).pattern, PatternKind::Waves);
  EXPECT_DOUBLE_EQ(normal_of(s, 5).amount, 1.5);
}

TEST(Normal, ListPatternEntriesAndAmount) {
  auto s = parse(
      "sphere { 0, 1 normal { checker normal { bumps 0.2 }, normal { dents 0.3 } 0.8 } }\n"
      "sphere { 0, 1 normal { hexagon normal { bumps } } }\n");
  const auto& n = normal_of(s);
  EXPECT_EQ(n.pattern, PatternKind::Checker);
  ASSERT_EQ(n.entries.size(), 2u);
  EXPECT_EQ(n.entries[0]->pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(n.entries[0]->amount, 0.2);
  EXPECT_EQ(n.entries[1]->pattern, PatternKind::Dents);
  EXPECT_DOUBLE_EQ(n.amount, 0.8);
  // Entries not written are flat (null).
  const auto& h = normal_of(s, 1);
  ASSERT_EQ(h.entries.size(), 3u);
  EXPECT_TRUE(h.entries[0]);
  EXPECT_FALSE(h.entries[1]);
  EXPECT_FALSE(h.entries[2]);
}

TEST(Normal, NormalMapAndSlopeMap) {
  auto s = parse(
      "sphere { 0, 1 normal { gradient x 0.5 normal_map { [0.2 bumps 0.1] [0.8 dents scale 2] } "
      "} }\n"
      "sphere { 0, 1 normal { marble slope_map { [0 <0, 1>] [0.5, <1, 0>] [1 <0, -1>] } } }\n");
  const auto& n = normal_of(s);
  EXPECT_EQ(n.pattern, PatternKind::Gradient);
  EXPECT_EQ(n.params.vector, scene::Vec3(1, 0, 0));
  ASSERT_EQ(n.normal_map.size(), 2u);
  EXPECT_DOUBLE_EQ(n.normal_map[0].value, 0.2);
  EXPECT_EQ(n.normal_map[0].normal->pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(n.normal_map[0].normal->amount, 0.1);
  EXPECT_EQ(n.normal_map[1].normal->transform.point({1, 0, 0}), scene::Vec3(2, 0, 0));
  const auto& m = normal_of(s, 1);
  ASSERT_EQ(m.slope_map.size(), 3u);
  EXPECT_DOUBLE_EQ(m.slope_map[1].value, 0.5);
  EXPECT_EQ(m.slope_map[1].height_slope, scene::Vec2(1, 0));
  EXPECT_EQ(m.slope_map[2].height_slope, scene::Vec2(0, -1));
}

TEST(Normal, BumpMap) {
  auto s = parse(
      "sphere { 0, 1 normal { bump_map { png \"bumpmap_.png\" bump_size 3 use_color "
      "interpolate 2 once } } }\n");
  const auto& n = normal_of(s);
  EXPECT_EQ(n.pattern, PatternKind::ImageMap);
  ASSERT_TRUE(n.image);
  EXPECT_NE(n.image->file.find("bumpmap_.png"), std::string::npos);
  EXPECT_EQ(n.image->interpolate, 2);
  EXPECT_TRUE(n.image->once);
  EXPECT_DOUBLE_EQ(n.amount, 3);
  EXPECT_TRUE(n.bump_use_color);
}

TEST(Normal, IdentifiersAndMapValues) {
  auto s = parse(
      "#declare N = normal { bumps 0.3 scale 2 }\n"
      "#declare NM = normal_map { [0 bumps] [1 dents] }\n"
      "#declare SM = slope_map { [0 <0, 1>] [1 <1, 0>] }\n"
      "#declare A = array[2] { normal { waves 0.1 }, normal { ripples 0.2 } }\n"
      "#declare MA = array[2] { normal_map { [0 bumps] }, normal_map { [0 dents] [1 waves] } }\n"
      "#declare P = pigment { rgb 1 }\n"
      "#declare F = finish { phong 1 }\n"
      "sphere { 0, 1 normal { N translate x } }\n"
      "sphere { 0, 1 normal { gradient y normal_map { NM } } }\n"
      "sphere { 0, 1 normal { wood slope_map { SM } } }\n"
      "sphere { 0, 1 normal { A[1] } }\n"
      "sphere { 0, 1 texture { P N F } }\n"
      "sphere { 0, 1 normal { bozo normal_map { MA[1] } } }\n"
      "sphere { 0, 1 normal { N 0.9 } }\n");
  const auto& a = normal_of(s, 0);
  EXPECT_EQ(a.pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(a.amount, 0.3);
  EXPECT_EQ(a.transform.point({0, 0, 0}), scene::Vec3(1, 0, 0));
  EXPECT_EQ(a.transform.point({1, 0, 0}), scene::Vec3(3, 0, 0));  // scale 2, then translate x
  ASSERT_EQ(normal_of(s, 1).normal_map.size(), 2u);
  EXPECT_EQ(normal_of(s, 1).normal_map[1].normal->pattern, PatternKind::Dents);
  ASSERT_EQ(normal_of(s, 2).slope_map.size(), 2u);
  EXPECT_EQ(normal_of(s, 3).pattern, PatternKind::Ripples);
  const auto& t = *s.objects[4]->texture;
  ASSERT_TRUE(t.normal && t.pigment && t.finish);
  EXPECT_EQ(t.normal->pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(t.finish->phong, 1);
  const auto& from_array = normal_of(s, 5);
  ASSERT_EQ(from_array.normal_map.size(), 2u);
  EXPECT_EQ(from_array.normal_map[1].normal->pattern, PatternKind::Waves);
  EXPECT_EQ(normal_of(s, 6).pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(normal_of(s, 6).amount, 0.9);
}

TEST(Normal, EveryPlaceKeepsIt) {
  auto s = parse(
      "#default { normal { bumps 0.25 } }\n"
      "camera { location -5*z look_at 0 normal { ripples 0.2 } }\n"
      "sphere { 0, 1 pigment { rgb 1 } }\n"
      "blob { threshold 0.5 sphere { 0, 1, 1 normal { dents 0.6 } } }\n");
  ASSERT_TRUE(s.camera.normal);
  EXPECT_EQ(s.camera.normal->pattern, PatternKind::Ripples);
  ASSERT_TRUE(s.objects[0]->texture->normal);  // from #default
  EXPECT_DOUBLE_EQ(s.objects[0]->texture->normal->amount, 0.25);
  const auto& blob = std::get<scene::Blob>(s.objects[1]->shape);
  ASSERT_EQ(blob.components.size(), 1u);
  ASSERT_TRUE(blob.components[0].texture && blob.components[0].texture->normal);
  EXPECT_EQ(blob.components[0].texture->normal->pattern, PatternKind::Dents);
}

TEST(Normal, ObjectNormalIsPlacedWhereWritten) {
  // A normal after the object's transform stays where it is written, as a pigment does.
  auto s = parse("sphere { 0, 1 pigment { rgb 1 } translate 2*x normal { bumps } }\n");
  const auto& o = *s.objects[0];
  scene::Vec3 world =
      o.texture->normal->transform.then(o.texture->transform).then(o.transform).point({0, 0, 0});
  EXPECT_EQ(world, scene::Vec3(0, 0, 0));
}

TEST(Normal, DrawnNormalsSayNothing) {
  // The language keeps normals silently and the renderer draws them (issue 15), warps too.
  auto s = parse(
      "#declare N = normal { bumps }\n#declare Unused = normal { dents }\n"
      "sphere { 0, 1 normal { N } }\nsphere { 0, 1 texture { normal { N } } translate x }\n"
      "sphere { 0, 1 normal { gradient x warp { repeat x } } translate y }\n");
  EXPECT_TRUE(s.unsupported.empty());
  std::vector<std::string> warnings;
  render::build_scene(s, [&](const std::string& w) { warnings.push_back(w); });
  for (const auto& w : warnings) EXPECT_EQ(w.find("normal"), std::string::npos) << w;
}

TEST(Normal, Errors) {
  expect_error("sphere { 0, 1 normal { bumps 0.5 frob } }", "1:34", "normal modifier");
  expect_error("sphere { 0, 1 normal { checker bumps, dents } }", "1:39", "expected a float");
  expect_error("sphere { 0, 1 normal { bumps", "1:22", "unclosed");
  expect_error("sphere { 0, 1 normal { marble slope_map { [0 <0, 1> } } }", "1:53", "']'");
  expect_error("sphere { 0, 1 normal { marble slope_map { 0 } } }", "1:43", "'['");
  expect_error("sphere { 0, 1 normal { bump_map { png \"nope.png\" } } }", "1:39", "cannot find");
  expect_error("sphere { 0, 1 normal { bump_map { png \"bumpmap_.png\" frob } } }", "1:54",
               "bump_map modifier");
}

}  // namespace
}  // namespace strale::sdl::test
