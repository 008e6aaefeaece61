// media { } and density { }: every item with POV-Ray 3.7's defaults, densities with their
// patterns, maps and lists, identifiers, interior and atmospheric media, and errors.
#include <gtest/gtest.h>

#include "sdl/parse.h"
#include "test_util.h"

namespace strale::sdl::test {
namespace {

using scene::PatternKind;

const scene::Media& interior_media(const scene::Scene& s, size_t object = 0, size_t i = 0) {
  return *s.objects.at(object)->interior->media.at(i);
}

TEST(Media, DefaultsAreThoseOfTheReferenceManual) {
  auto s = parse("sphere { 0, 1 hollow interior { media { } } }\n");
  const auto& m = interior_media(s);
  EXPECT_EQ(m.method, 3);
  EXPECT_EQ(m.intervals, 1);
  EXPECT_EQ(m.samples_min, 1);
  EXPECT_EQ(m.samples_max, 1);
  EXPECT_DOUBLE_EQ(m.confidence, 0.9);
  EXPECT_DOUBLE_EQ(m.variance, 1.0 / 128);
  EXPECT_DOUBLE_EQ(m.ratio, 0.9);
  EXPECT_DOUBLE_EQ(m.jitter, 0);
  EXPECT_EQ(m.aa_level, 3);
  EXPECT_DOUBLE_EQ(m.aa_threshold, 0.1);
  EXPECT_EQ(m.absorption, scene::Color(0, 0, 0));
  EXPECT_EQ(m.emission, scene::Color(0, 0, 0));
  EXPECT_EQ(m.scattering, scene::ScatteringType::None);
  EXPECT_DOUBLE_EQ(m.extinction, 1);
  EXPECT_TRUE(m.collect);
  EXPECT_TRUE(m.density.empty());
}

TEST(Media, EveryItemReadBack) {
  auto s = parse(
      "sphere { 0, 1 hollow interior { media { method 2 intervals 4 samples 2, 5 confidence "
      "0.8 variance 0.01 ratio 0.7 jitter 0.5 aa_level 4 aa_threshold 0.2 absorption 0.1 "
      "emission <1, 0, 0> scattering { 5, <0.1, 0.2, 0.3> eccentricity 0.3 extinction 0.8 } "
      "collect off } media { samples 7 } } }\n");
  const auto& m = interior_media(s);
  EXPECT_EQ(m.method, 2);
  EXPECT_EQ(m.intervals, 4);
  EXPECT_EQ(m.samples_min, 2);
  EXPECT_EQ(m.samples_max, 5);
  EXPECT_DOUBLE_EQ(m.confidence, 0.8);
  EXPECT_DOUBLE_EQ(m.variance, 0.01);
  EXPECT_DOUBLE_EQ(m.ratio, 0.7);
  EXPECT_DOUBLE_EQ(m.jitter, 0.5);
  EXPECT_EQ(m.aa_level, 4);
  EXPECT_DOUBLE_EQ(m.aa_threshold, 0.2);
  EXPECT_EQ(m.absorption, scene::Color(0.1, 0.1, 0.1));
  EXPECT_EQ(m.emission, scene::Color(1, 0, 0));
  EXPECT_EQ(m.scattering, scene::ScatteringType::Henyey_Greenstein);
  EXPECT_EQ(m.scattering_color, scene::Color(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(m.eccentricity, 0.3);
  EXPECT_DOUBLE_EQ(m.extinction, 0.8);
  EXPECT_FALSE(m.collect);
  const auto& second = interior_media(s, 0, 1);  // one number: fewest and most alike
  EXPECT_EQ(second.samples_min, 7);
  EXPECT_EQ(second.samples_max, 7);
}

TEST(Media, DensitiesMultiplyInOrderAndTransformsMoveTheEarlierOnes) {
  auto s = parse(
      "sphere { 0, 1 hollow interior { media { density { spherical color_map { [0 rgb 0] [1 "
      "rgb 1] } } scale 2 density { bozo density_map { [0 rgb 0] [0.5 granite] [1 rgb 1] } } "
      "density { checker density { rgb 1 }, density { rgb 0.5 } } density { rgb <1, 0.5, "
      "0.25> } } } }\n");
  const auto& m = interior_media(s);
  ASSERT_EQ(m.density.size(), 4u);
  const auto& a = *m.density[0];
  EXPECT_EQ(a.pattern, PatternKind::Spherical);
  ASSERT_EQ(a.color_map.size(), 2u);
  EXPECT_EQ(a.color_map[1].color, scene::Color(1, 1, 1));
  EXPECT_EQ(a.transform.point({1, 0, 0}), scene::Vec3(2, 0, 0));
  const auto& b = *m.density[1];
  EXPECT_EQ(b.pattern, PatternKind::Bozo);
  EXPECT_EQ(b.transform.point({1, 0, 0}), scene::Vec3(1, 0, 0));  // written after the scale
  ASSERT_EQ(b.density_map.size(), 3u);
  EXPECT_EQ(b.density_map[1].density->pattern, PatternKind::Granite);
  EXPECT_EQ(b.density_map[2].density->color, scene::Color(1, 1, 1));
  const auto& c = *m.density[2];
  EXPECT_EQ(c.pattern, PatternKind::Checker);
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_EQ(c.entries[1]->color, scene::Color(0.5, 0.5, 0.5));
  EXPECT_EQ(m.density[3]->pattern, PatternKind::Solid);
  EXPECT_EQ(m.density[3]->color, scene::Color(1, 0.5, 0.25));
}

TEST(Media, IdentifiersAndAtmosphericMedia) {
  auto s = parse(
      "#declare D = density { spherical scale 3 }\n"
      "#declare DM = density_map { [0 rgb 0] [1 rgb 1] }\n"
      "#declare M = media { emission 0.5 density { D translate y } }\n"
      "#declare A = array[1] { media { absorption 1 } }\n"
      "media { M samples 3 }\n"
      "media { A[0] }\n"
      "sphere { 0, 1 hollow interior { media { M } } }\n");
  ASSERT_EQ(s.media.size(), 2u);
  const auto& m = *s.media[0];
  EXPECT_EQ(m.emission, scene::Color(0.5, 0.5, 0.5));
  EXPECT_EQ(m.samples_min, 3);
  ASSERT_EQ(m.density.size(), 1u);
  EXPECT_EQ(m.density[0]->pattern, PatternKind::Spherical);
  EXPECT_EQ(m.density[0]->transform.point({0, 0, 0}), scene::Vec3(0, 1, 0));
  EXPECT_EQ(m.density[0]->transform.point({1, 0, 0}), scene::Vec3(3, 1, 0));
  EXPECT_EQ(s.media[1]->absorption, scene::Color(1, 1, 1));
  EXPECT_EQ(interior_media(s).emission, scene::Color(0.5, 0.5, 0.5));
}

TEST(Media, OneWarningPerMediaWritten) {
  auto s = parse("media { }\nsphere { 0, 1 hollow interior { media { } } }\n");
  ASSERT_EQ(s.unsupported.size(), 2u);
  EXPECT_NE(s.unsupported[0].find("media at test.pov:1:1"), std::string::npos);
  EXPECT_NE(s.unsupported[1].find("media at test.pov:2:33"), std::string::npos);
}

TEST(Media, Errors) {
  expect_error("media { method 4 }", "1:16", "method must be 1, 2 or 3");
  expect_error("media { intervals 0 }", "1:19", "intervals must be at least 1");
  expect_error("media { samples 5, 2 }", "1:20", "most samples");
  expect_error("media { scattering { 6, 1 } }", "1:22", "scattering type");
  expect_error("media { scattering { 1, 1 eccentricity 0.5 } }", "1:27", "only for scattering");
  expect_error("media { frob }", "1:9", "expected a media item");
  expect_error("media { density { bozo frob } }", "1:24", "density modifier");
  expect_error("media { density { checker rgb 1, rgb 0 } }", "1:32", "density modifier");
  expect_error(
      "#declare DM = density_map { [0 rgb 0] [1 rgb 1] }\n"
      "media { density { bozo density_map { DM } } }",
      "2:38", "'['");
  expect_error("media { density { bozo", "1:17", "unclosed");
}

}  // namespace
}  // namespace strale::sdl::test
