// Runs every probe scene with `strale --parse-only +GD<file>` and requires its #debug output to
// equal POV-Ray 3.7's (expected/NAME.txt) exactly; probes named in pending.txt are skipped.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> probe_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(STRALE_PROBES_DIR))
    if (e.path().extension() == ".pov") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// pending.txt: "NAME.pov | reason" per line; '#' starts a comment.
std::map<std::string, std::string> pending_probes() {
  std::map<std::string, std::string> pending;
  std::ifstream in(std::string(STRALE_PROBES_DIR) + "/pending.txt");
  for (std::string line; std::getline(in, line);) {
    const auto bar = line.find('|');
    if (line.empty() || line[0] == '#' || bar == std::string::npos) continue;
    std::string name = line.substr(0, line.find_first_of(" .|"));
    pending[name] = line.substr(line.find_first_not_of(" ", bar + 1));
  }
  return pending;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

class Probe : public testing::TestWithParam<std::string> {};

TEST_P(Probe, DebugOutputEqualsPovRay) {
  const std::string name = GetParam();
  const auto pending = pending_probes();
  if (auto it = pending.find(name); it != pending.end()) GTEST_SKIP() << "pending: " << it->second;
  const fs::path expected_file = fs::path(STRALE_PROBES_DIR) / "expected" / (name + ".txt");
  ASSERT_TRUE(fs::exists(expected_file)) << "run scripts/sdl-probes.sh --refresh";
  const fs::path out = fs::path(STRALE_PROBES_OUT) / (name + ".debug.txt");
  fs::remove(out);
  const std::string cmd = std::string("cd '") + STRALE_PROBES_DIR + "' && '" + STRALE_EXE +
                          "' --parse-only +W16 +H16 +I" + name + ".pov +GD'" + out.string() +
                          "' 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string log;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) log.append(buf, n);
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;

  const auto want = lines_of(read_text(expected_file));
  const auto got = lines_of(read_text(out));
  for (size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
    const std::string w = i < want.size() ? want[i] : "<no line>";
    const std::string g = i < got.size() ? got[i] : "<no line>";
    if (w != g) {
      ADD_FAILURE() << name << " line " << i + 1 << ": POV-Ray [" << w << "], strale [" << g
                    << "]\n"
                    << log;
      break;  // later lines usually differ for the same reason
    }
  }
  EXPECT_EQ(read_text(out), read_text(expected_file)) << "byte-for-byte (line ends, last newline)";
}

INSTANTIATE_TEST_SUITE_P(Sdl, Probe, testing::ValuesIn(probe_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
