// Parser statistics with POV-Ray 3.7's counting rules; every expected count below was printed
// by POV-Ray 3.7 (povray +I... -D -F +W16 +H16) for the same scene text.
#include <gtest/gtest.h>

#include "test_util.h"

namespace strale::sdl::test {
namespace {

struct Case {
  const char* scene;
  int finite, infinite, lights;
};

const Case kCases[] = {
    {"union { sphere{0,1} sphere{x,1} }", 2, 0, 0},
    {"union { sphere{0,1} sphere{x,1} pigment{rgb 1} translate x }", 2, 0, 0},
    {"union { sphere{0,1} union { sphere{x,1} sphere{y,1}} }", 3, 0, 0},
    {"union { sphere{0,1} sphere{x,1} bounded_by{sphere{0,2}} }", 1, 0, 0},
    {"union { sphere{0,1} sphere{x,1} inverse }", 1, 0, 0},
    {"union { sphere{0,1} sphere{x,1} split_union off }", 1, 0, 0},
    {"union { plane{y,0} plane{x,0} }", 0, 2, 0},
    {"light_source { 0 1 }", 0, 0, 1},
    {"light_source { 0 1 looks_like { sphere {0, 1} } }", 1, 0, 1},
    // A transformed union recomputes its children's boxes without their bounded_by.
    {"union { sphere{0,1} plane{y,0 bounded_by{sphere{0,1}}} translate x }", 1, 1, 0},
    {"union { sphere{0,1} plane{y,0 bounded_by{sphere{0,1}}} }", 2, 0, 0},
    {"union { sphere{0,1} plane{y,0 clipped_by{sphere{0,1}}} translate x }", 2, 0, 0},
    {"union { sphere{0,1} union { plane{y,0 bounded_by{sphere{0,1}}} sphere{0,1}} scale 2 }", 2, 1,
     0},
    {"#declare B = box { 0, 1 } union { light_source { 0 1 looks_like { B } } sphere { x, 1 } }", 2,
     0, 1},
    {"union { light_source { 0 1 } light_source { 0 1 } sphere{0,1} }", 1, 0, 2},
    {"intersection { plane{y,0} plane{-y,1} }", 0, 1, 0},
    {"intersection { plane{y,0} sphere{0,1} inverse }", 1, 0, 0},
    {"difference { plane{y,0} sphere{0,1} } difference { sphere{0,1} plane{y,0} }", 1, 1, 0},
    {"merge { plane{y,0} sphere{0,1} }", 0, 1, 0},
    {"sphere{0,1 inverse }", 1, 0, 0},
    {"box{0,1} cylinder{0,1,1} cone{0,1,1,0} disc{0,y,1} triangle{0,x,y} polygon{4,0,x,y,0}", 6, 0,
     0},
    {"#declare U=union { sphere{0,1} sphere{x,1} }; object { U pigment{rgb 1} }", 2, 0, 0},
    {"sphere{0,1e4}", 0, 1, 0},  // POV-Ray calls a bounding box over 2e10 in volume infinite
    {"sphere{0,1000}", 1, 0, 0},
    {"sphere{0,1e9 scale 1e-6}", 1, 0, 0},
    {"box{0,<2e10,1,1>} box{0,<2.01e10,1,1>}", 1, 1, 0},
    {"disc{0,y,1e6} disc{0,y,2e6}", 1, 1, 0},
    {"triangle{0,1e9*x,1e9*z}", 1, 0, 0},
    {"polygon{4,0,2e6*x,2e6*z,0} polygon{4,0,5e6*x,5e6*z,0}", 1, 1, 0},
    {"plane{y, 1} plane{y, 1 clipped_by {sphere{0,1}} }", 1, 1, 0},
};

TEST(Statistics, MatchPovRay) {
  for (const auto& c : kCases) {
    scene::Scene s = parse(c.scene);
    EXPECT_EQ(s.stats.finite_objects, c.finite) << c.scene;
    EXPECT_EQ(s.stats.infinite_objects, c.infinite) << c.scene;
    EXPECT_EQ(s.stats.light_sources, c.lights) << c.scene;
  }
}

TEST(Statistics, Ex3) {
  scene::Scene s = parse_file(STRALE_EXAMPLES_DIR "/Ex3.pov", options());
  EXPECT_EQ(s.stats.finite_objects, 2);
  EXPECT_EQ(s.stats.infinite_objects, 2);
  EXPECT_EQ(s.stats.light_sources, 1);
}

TEST(Statistics, ObjectsMadeInLoops) {
  std::string text =
      "#declare I = 0;\n#while (I < 250)\n  sphere { <I, 0, 0>, 0.4 }\n"
      "  #declare I = I + 1;\n#end\nplane { y, 0 }\n";
  scene::Scene s = parse(text);
  EXPECT_EQ(s.stats.finite_objects, 250);
  EXPECT_EQ(s.stats.infinite_objects, 1);
  EXPECT_EQ(s.objects.size(), 251u);
}

}  // namespace
}  // namespace strale::sdl::test
