// The map blocks read by one grammar (pigment_map, normal_map, slope_map, texture_map,
// density_map): entries, left-out weights, identifiers and each map's own errors; the colour
// forms a light source takes; photons blocks' errors.
#include <gtest/gtest.h>

#include "sdl/parse.h"
#include "test_util.h"

namespace strale::sdl::test {
namespace {

TEST(MapBlocks, EveryMapNamesItselfWhenAnEntryDoesNotStartWithABracket) {
  expect_error("sphere { 0, 1 pigment { bozo pigment_map {\n0 } } }", "2:1",
               "expected '[' to start a pigment map entry");
  expect_error("sphere { 0, 1 normal { bumps normal_map {\n0 } } }", "2:1",
               "expected '[' to start a normal map entry");
  expect_error("sphere { 0, 1 normal { bumps slope_map {\n0 } } }", "2:1",
               "expected '[' to start a slope map entry");
  expect_error("sphere { 0, 1 texture { bozo texture_map {\n0 } } }", "2:1",
               "expected '[' to start a texture map entry");
  expect_error("sphere { 0, 1 hollow interior { media { density { bozo density_map {\n0 } } } } }",
               "2:1", "expected '[' to start a density map entry");
}

TEST(MapBlocks, UnclosedMapsAndSlopeEntries) {
  expect_error("sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1]", "1:42", "unclosed");
  expect_error("sphere { 0, 1 normal { bumps slope_map { [0 <0, 1>\n0] } } }", "2:1",
               "expected ']' to end the slope map entry");
}

TEST(MapBlocks, AverageWeightsMayBeLeftOutButSlopeValuesMayNot) {
  auto s = parse(
      "sphere { 0, 1 pigment { average pigment_map { [rgb 1] [2 rgb 0] } } }\n"
      "sphere { 0, 1 normal { average normal_map { [bumps] [3 dents] } } }\n"
      "sphere { 0, 1 texture { average texture_map { [pigment { rgb 1 }] [0.5 pigment { "
      "rgb 0 }] } } }\n");
  const auto& pm = s.objects.at(0)->texture->pigment->pigment_map;
  ASSERT_EQ(pm.size(), 2u);
  EXPECT_EQ(pm[0].value, 1);
  EXPECT_EQ(pm[1].value, 2);
  const auto& nm = s.objects.at(1)->texture->normal->normal_map;
  ASSERT_EQ(nm.size(), 2u);
  EXPECT_EQ(nm[0].value, 1);
  EXPECT_EQ(nm[1].value, 3);
  const auto& tm = s.objects.at(2)->texture->texture_map;
  ASSERT_EQ(tm.size(), 2u);
  EXPECT_EQ(tm[0].value, 1);
  EXPECT_EQ(tm[1].value, 0.5);
  EXPECT_NE(error_of("sphere { 0, 1 normal { bumps slope_map { [<0, 1>] } } }"), "");
}

TEST(MapBlocks, AnIdentifierStandsAloneAndReplacesEarlierEntries) {
  auto s = parse(
      "#declare PM = pigment_map { [0 rgb 0] [0.25 rgb 0.5] [1 rgb 1] }\n"
      "#declare SM = slope_map { [0 <0, 1>] [1 <1, 0>] }\n"
      "sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1] } pigment_map { PM } } }\n"
      "sphere { 0, 1 normal { bumps slope_map { SM } } }\n");
  const auto& pm = s.objects.at(0)->texture->pigment->pigment_map;
  ASSERT_EQ(pm.size(), 3u);
  EXPECT_EQ(pm[1].value, 0.25);
  const auto& sm = s.objects.at(1)->texture->normal->slope_map;
  ASSERT_EQ(sm.size(), 2u);
  EXPECT_EQ(sm[1].height_slope, scene::Vec2(1, 0));
  expect_error(
      "#declare PM = pigment_map { [0 rgb 0] [1 rgb 1] }\n"
      "sphere { 0, 1 pigment { bozo pigment_map { PM [0.5 rgb 1] } } }",
      "2:47", "");
}

TEST(LightColor, EveryColourFormIsTaken) {
  // srgb 1 is linear 1, so each form's channels come out as written.
  auto s = parse(
      "global_settings { assumed_gamma 1 }\n"
      "light_source { 0, rgb 0 srgbf <1, 1, 1, 0.5> }\n"
      "light_source { 0, rgb 0 srgbt <1, 0, 1, 0.25> }\n"
      "light_source { 0, rgb 0 srgbft <0, 1, 0, 0, 0> }\n"
      "light_source { 0, rgb 0 color red 1 }\n");
  ASSERT_EQ(s.lights.size(), 4u);
  EXPECT_DOUBLE_EQ(s.lights[0].color.r, 1);
  EXPECT_EQ(s.lights[1].color.g, 0);
  EXPECT_DOUBLE_EQ(s.lights[1].color.b, 1);
  EXPECT_DOUBLE_EQ(s.lights[2].color.g, 1);
  EXPECT_EQ(s.lights[3].color.r, 1);
}

TEST(Photons, NonKeywordsAndUnclosedBlocks) {
  expect_error("sphere { 0, 1 photons { 3 } }", "1:25", "expected a photons item of an object");
  expect_error("light_source { 0, 1 photons { reflection on", "1:29", "unclosed");
}

}  // namespace
}  // namespace strale::sdl::test
