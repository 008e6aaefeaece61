// Strale's own designs of POV-Ray's material libraries (docs/includes.md) say so once per file,
// so that a picture that differs from POV-Ray's there is never a silent difference.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_util.h"

using namespace strale;
using namespace strale::sdl;
using strale::sdl::test::options;

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(DesignIncludes, EachOwnDesignIsNamedOnce) {
  std::string warnings;
  parse_string("#include \"woods.inc\"\n#include \"woods.inc\"\n#include \"math.inc\"\n",
               "scene.pov", options(nullptr, &warnings));
  // woods.inc includes woodmaps.inc: both are designs; math.inc holds facts only.
  EXPECT_EQ(count(warnings, "woods.inc is Strale's own design"), 1) << warnings;
  EXPECT_EQ(count(warnings, "woodmaps.inc is Strale's own design"), 1) << warnings;
  EXPECT_EQ(count(warnings, "math.inc"), 0) << warnings;
  EXPECT_NE(warnings.find("scene.pov:1:1: warning: woods.inc is Strale's own design"),
            std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find("+L/usr/share/povray-3.7/include"), std::string::npos) << warnings;
}

TEST(DesignIncludes, OwnDataFilesAreNamedOnce) {
  std::string warnings;
  parse_string(
      "plane { y, 0 pigment { image_map { png \"test.png\" } } }\n"
      "plane { y, 0 pigment { image_map { png \"test.png\" } } }\n",
      "scene.pov", options(nullptr, &warnings));
  EXPECT_EQ(count(warnings, "test.png is Strale's own file under POV-Ray's name"), 1) << warnings;
  EXPECT_NE(warnings.find("scene.pov:1:40: warning: test.png"), std::string::npos) << warnings;
}

TEST(DesignIncludes, AFileOfTheSameNameElsewhereIsNotNamed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "strale_design_includes_test";
  fs::create_directories(dir);
  std::ofstream(dir / "woods.inc") << "#declare My_Wood = 1;\n";
  std::string warnings;
  ParseOptions o = options(nullptr, &warnings);
  o.library_paths.insert(o.library_paths.begin(), dir.string());
  auto s = parse_string("#include \"woods.inc\"\n#debug str(My_Wood, 0, 0)\n", "scene.pov", o);
  EXPECT_EQ(warnings.find("own design"), std::string::npos) << warnings;
  fs::remove_all(dir);
}

TEST(Clock, ClockOnIsOneWhenAClockIsGiven) {
  std::string debug;
  ParseOptions o = options(&debug);
  parse_string("#debug concat(str(clock_on, 0, 0), \" \", str(clock, 0, 2))", "c.pov", o);
  EXPECT_EQ(debug, "0 0.00");
  debug.clear();
  o.clock = 0.25, o.clock_on = true;
  parse_string("#debug concat(str(clock_on, 0, 0), \" \", str(clock, 0, 2))", "c.pov", o);
  EXPECT_EQ(debug, "1 0.25");
}
