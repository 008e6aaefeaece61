// libFuzzer entry over the strale command line and INI files: the input's lines are the
// arguments up to a line "--INI--"; what follows is an INI file, given as one more argument.
// Parsing must give options or an OptionError; anything else is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "app/strale/options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n--INI--\n";
  const size_t split = text.find(marker);
  std::vector<std::string> args;
  const std::string head = text.substr(0, split);
  for (size_t at = 0; at <= head.size();) {
    size_t end = head.find('\n', at);
    if (end == std::string::npos) end = head.size();
    args.push_back(head.substr(at, end - at));
    at = end + 1;
  }
  // Arguments naming files other than the INI below would read the fuzzer's disk: dropped.
  for (auto& a : args)
    if (a.find(".ini") != std::string::npos) a = "+W1";
  if (split != std::string::npos) {
    static const std::string ini = "options_fuzz." + std::to_string(::getpid()) + ".ini";
    std::ofstream(ini, std::ios::binary) << text.substr(split + marker.size());
    args.push_back(ini);
  }
  try {
    strale::app::Options o = strale::app::parse_command_line(args);
    (void)strale::app::resolve_region(o);
    (void)strale::app::output_path(o);
  } catch (const strale::app::OptionError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
