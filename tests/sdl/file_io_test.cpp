// #fopen/#write/#read/#fclose and issue 3's folder rules.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_util.h"

namespace strale::sdl::test {
namespace {

namespace fs = std::filesystem;

struct FileIo : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir =
        fs::temp_directory_path() /
        ("strale_sdl_fileio_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "out");
  }
  void TearDown() override { fs::remove_all(dir); }
  ParseOptions opts(std::string* dbg) {
    auto o = options(dbg);
    o.write_dir = (dir / "out").string();
    return o;
  }
  std::string error(const std::string& text) {
    try {
      parse_string(text, "io.pov", opts(nullptr));
    } catch (const ParseError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(FileIo, WriteThenReadBack) {
  std::string dbg;
  parse_string(
      "#fopen F \"data.txt\" write\n"
      "#write (F, \"\\\"Testing 123\\\",\", 5, \",\", <1, 2, 3>, \"\\n\")\n"
      "#fclose F\n"
      "#fopen F \"data.txt\" read\n"
      "#read (F, S, N, V)\n"
      "#fclose F\n"
      "#debug concat(S, \"|\", str(N, 0, 1), \"|\", vstr(3, V, \",\", 0, 0))\n",
      "io.pov", opts(&dbg));
  EXPECT_EQ(dbg, "Testing 123|5.0|1,2,3");
  std::ifstream in(dir / "out" / "data.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "\"Testing 123\",5,<1,2,3>");
}

TEST_F(FileIo, EndOfFileUndefinesTheHandle) {
  std::ofstream(dir / "out" / "n.txt") << "1, 2, 3";
  std::string dbg;
  parse_string(
      "#declare Sum = 0; #fopen F \"n.txt\" read\n"
      "#while (defined(F)) #read (F, X) #if (defined(F)) #declare Sum = Sum + X; #end #end\n"
      "#debug str(Sum, 0, 0)",
      "io.pov", opts(&dbg));
  EXPECT_EQ(dbg, "6");
}

TEST_F(FileIo, WritingOutsideTheOutputFolderIsRefused) {
  std::string e = error("#fopen F \"../escape.txt\" write");
  EXPECT_NE(e.find("io.pov:1:1"), std::string::npos) << e;
  EXPECT_NE(e.find("escape.txt"), std::string::npos) << e;
  EXPECT_NE(e.find("output image's folder"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "escape.txt"));
}

TEST_F(FileIo, ReadingOutsideTheAllowedFoldersIsRefused) {
  std::ofstream(dir / "secret.txt") << "42";
  std::string e = error("#fopen F \"" + (dir / "secret.txt").string() + "\" read");
  EXPECT_NE(e.find("secret.txt"), std::string::npos) << e;
  EXPECT_NE(e.find("read only below"), std::string::npos) << e;
}

TEST_F(FileIo, NoWriteFolderMeansNoWriting) {
  try {
    parse_string("#fopen F \"x.txt\" write", "io.pov", options());
    FAIL() << "wrote without a write folder";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("none is set"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strale::sdl::test
