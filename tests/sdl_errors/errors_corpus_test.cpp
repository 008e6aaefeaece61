// Runs `strale -F +I<case>` on every scene of cases/ listed in manifest.txt and checks the exit
// code, the reported file:line:column, a key phrase of the message and the include/macro chain.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ErrorCase {
  std::string scene;               // file in cases/ given to strale
  std::string where;               // file:line:column where the error is
  std::string phrase;              // must appear in the message
  std::vector<std::string> chain;  // file:line of each include/macro call that led there
  std::string pending;             // non-empty: strale does not pass this yet, and why
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, sep);) parts.push_back(trim(p));
  return parts;
}

std::vector<ErrorCase> load_manifest() {
  std::vector<ErrorCase> cases;
  std::ifstream in(std::string(STRALE_ERRORS_DIR) + "/manifest.txt");
  for (std::string line; std::getline(in, line);) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    auto f = split(line, '|');
    if (f.size() < 4) continue;
    ErrorCase c{f[0], f[1], f[2], {}, ""};
    if (f[3] != "-") c.chain = split(f[3], ',');
    if (f.size() > 4 && f[4].rfind("pending:", 0) == 0) c.pending = trim(f[4].substr(8));
    cases.push_back(c);
  }
  return cases;
}

// Output (stdout and stderr) and exit code of strale run in the cases folder.
std::pair<std::string, int> run_strale(const std::string& scene) {
  const std::string cmd = std::string("cd '") + STRALE_ERRORS_DIR + "/cases' && '" + STRALE_EXE +
                          "' -F -D +W16 +H16 +I" + scene + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {"popen failed", -1};
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// True when `text` holds `place` as a whole file name (preceded by start, '/', space or quote).
bool names_place(const std::string& text, const std::string& place, size_t from = 0) {
  for (size_t at = text.find(place, from); at != std::string::npos; at = text.find(place, at + 1)) {
    if (at == 0) return true;
    const char before = text[at - 1];
    const size_t after = at + place.size();
    const bool whole_number =
        after >= text.size() || !std::isdigit(static_cast<unsigned char>(text[after]));
    if ((before == '/' || before == ' ' || before == '\n' || before == '\'' || before == '"') &&
        whole_number)
      return true;
  }
  return false;
}

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.scene;
}

class ErrorCorpus : public testing::TestWithParam<ErrorCase> {};

TEST_P(ErrorCorpus, ReportsLocationPhraseAndChain) {
  const ErrorCase& c = GetParam();
  if (!c.pending.empty()) GTEST_SKIP() << "pending: " << c.pending;
  const auto [out, code] = run_strale(c.scene);
  EXPECT_EQ(code, 1) << out;
  EXPECT_TRUE(names_place(out, c.where + ": error")) << "expected " << c.where << "\n" << out;
  EXPECT_NE(out.find(c.phrase), std::string::npos) << "phrase '" << c.phrase << "'\n" << out;
  const size_t first_line_end = out.find(c.where + ": error");
  for (const auto& link : c.chain)
    EXPECT_TRUE(names_place(out, link, first_line_end == std::string::npos ? 0 : first_line_end))
        << "chain link " << link << "\n"
        << out;
}

TEST(ErrorCorpusManifest, HasAtLeastFiftyCases) {
  EXPECT_GE(load_manifest().size(), 50u);
}

std::string case_name(const testing::TestParamInfo<ErrorCase>& info) {
  std::string n = info.param.scene.substr(0, info.param.scene.rfind('.'));
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Cases, ErrorCorpus, testing::ValuesIn(load_manifest()), case_name);

}  // namespace
