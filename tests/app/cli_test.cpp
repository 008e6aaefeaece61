// End-to-end checks of the strale executable on bad input: a diagnostic with file:line:column,
// a non-zero exit, no output image, and never a crash or a hang.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int exit_code = -1;  // 128 + signal when killed
  std::string err;
};

RunResult run_strale(const std::string& args, const fs::path& err_file) {
  // timeout(1) turns a hang into exit status 124.
  std::string cmd = "timeout 20 \"" STRALE_EXE "\" " + args + " 2>\"" + err_file.string() + "\" >/dev/null";
  int status = std::system(cmd.c_str());
  RunResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

fs::path work_dir() {
  fs::path d = fs::path(STRALE_BINARY_DIR) / "cli-test-out";
  fs::create_directories(d);
  return d;
}

struct BadScene {
  const char* file;     // in tests/app/bad
  const char* where;    // the file named by the diagnostic
  int line;             // its line; 0: any
  int column;           // its column; 0: any
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.file; }

class BadInput : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadInput, GivesLocatedDiagnosticAndNoImage) {
  const BadScene& c = GetParam();
  const fs::path scene = fs::path(STRALE_SOURCE_DIR) / "tests/app/bad" / c.file;
  const fs::path out = work_dir() / (std::string(c.file) + ".png");
  fs::remove(out);
  RunResult r = run_strale("+I\"" + scene.string() + "\" +O\"" + out.string() + "\" +W32 +H32",
                           work_dir() / (std::string(c.file) + ".err"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "an image was written despite the error";
  // The first line that says "error:" carries the location.
  std::smatch m;
  std::regex located(R"(([^\s:]+):(\d+):(\d+): error: (.+))");
  ASSERT_TRUE(std::regex_search(r.err, m, located)) << "no file:line:column: error: in\n" << r.err;
  EXPECT_EQ(fs::path(m[1].str()).filename().string(), c.where) << r.err;
  if (c.line) EXPECT_EQ(std::stoi(m[2].str()), c.line) << r.err;
  if (c.column) EXPECT_EQ(std::stoi(m[3].str()), c.column) << r.err;
  EXPECT_GT(m[4].str().size(), 8u) << "the message should say what is wrong";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadInput,
    ::testing::Values(BadScene{"unclosed_brace.pov", "unclosed_brace.pov", 0, 0},
                      BadScene{"unknown_keyword.pov", "unknown_keyword.pov", 3, 1},
                      BadScene{"missing_include.pov", "missing_include.pov", 2, 0},
                      BadScene{"wrong_type.pov", "wrong_type.pov", 2, 0},
                      BadScene{"index_out_of_range.pov", "index_out_of_range.pov", 3, 0},
                      BadScene{"macro_recursion.pov", "macro_recursion.pov", 0, 0},
                      BadScene{"unterminated_comment.pov", "unterminated_comment.pov", 2, 1},
                      BadScene{"unterminated_string.pov", "unterminated_string.pov", 2, 8},
                      BadScene{"extra_brace.pov", "extra_brace.pov", 2, 0},
                      BadScene{"bad_expression.pov", "bad_expression.pov", 2, 0},
                      BadScene{"error_in_include.pov", "include_with_error.inc", 3, 0}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(BadInput, ErrorInIncludeNamesTheChain) {
  const fs::path scene = fs::path(STRALE_SOURCE_DIR) / "tests/app/bad/error_in_include.pov";
  RunResult r = run_strale("-F +I\"" + scene.string() + "\"", work_dir() / "chain.err");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error_in_include.pov:2"), std::string::npos)
      << "the diagnostic should name the #include that led to the error:\n" << r.err;
}

// Random bytes and random token soup: every one must end in a diagnostic, not a crash or hang.
TEST(BadInput, RandomInputNeverCrashesOrHangs) {
  std::mt19937 rng(20261213);
  const char* words[] = {"sphere", "{", "}", "<", ">", ",", "#declare", "#macro", "#end", "#if",
                         "#while", "(", ")", "1", "0.5", "X", "=", ";", "pigment", "rgb",
                         "union", "#include", "\"", "/*", "*/", "[", "]", "-", "*", "/",
                         "camera", "translate", "#local", "array", ".", "?", ":", "#else"};
  for (int i = 0; i < 40; ++i) {
    const fs::path scene = work_dir() / ("random" + std::to_string(i) + ".pov");
    {
      std::ofstream f(scene, std::ios::binary);
      if (i % 2 == 0) {
        std::uniform_int_distribution<int> byte(0, 255);
        for (int k = 0; k < 400; ++k) f.put(char(byte(rng)));
      } else {
        std::uniform_int_distribution<size_t> pick(0, std::size(words) - 1);
        for (int k = 0; k < 120; ++k) f << words[pick(rng)] << (k % 7 ? " " : "\n");
      }
    }
    const fs::path out = work_dir() / ("random" + std::to_string(i) + ".png");
    fs::remove(out);
    RunResult r = run_strale("+I\"" + scene.string() + "\" +O\"" + out.string() + "\" +W8 +H8",
                             work_dir() / ("random" + std::to_string(i) + ".err"));
    EXPECT_LT(r.exit_code, 124) << scene << " crashed or hung (" << r.exit_code << "):\n" << r.err;
    if (r.exit_code != 0) {
      EXPECT_NE(r.err.find("error:"), std::string::npos) << scene << ":\n" << r.err;
      EXPECT_FALSE(fs::exists(out)) << scene;
    }
  }
}

TEST(CommandLine, BadOptionsAndMissingFiles) {
  RunResult r = run_strale("+Zq", work_dir() / "opt.err");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '+Zq'"), std::string::npos) << r.err;
  r = run_strale("+Ino_such_scene.pov", work_dir() / "missing.err");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no_such_scene.pov"), std::string::npos) << r.err;
  r = run_strale("", work_dir() / "none.err");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
