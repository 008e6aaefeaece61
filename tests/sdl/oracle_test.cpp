// Runs each tests/sdl/oracle/NAME.pov and compares its #debug output, line for line, with
// NAME.debug as POV-Ray 3.7 wrote it (scripts/sdl-oracle.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_util.h"

namespace strale::sdl::test {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

class Oracle : public ::testing::TestWithParam<std::string> {};

TEST_P(Oracle, DebugOutputMatchesPovRay) {
  std::filesystem::path dir = STRALE_SDL_TEST_DIR "/oracle";
  std::string name = GetParam();
  std::string got;
  try {
    parse_file((dir / (name + ".pov")).string(), options(&got));
  } catch (const ParseError& e) {
    FAIL() << e.what();
  }
  auto expected = lines(read(dir / (name + ".debug")));
  auto actual = lines(got);
  ASSERT_FALSE(expected.empty());
  for (size_t i = 0; i < std::max(expected.size(), actual.size()); ++i) {
    std::string e = i < expected.size() ? expected[i] : "<missing>";
    std::string a = i < actual.size() ? actual[i] : "<missing>";
    EXPECT_EQ(e, a) << name << ".pov debug line " << i + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Sdl, Oracle,
                         ::testing::Values("expressions", "colors", "directives", "switch",
                                           "random", "arrays", "extents"));

}  // namespace
}  // namespace strale::sdl::test
