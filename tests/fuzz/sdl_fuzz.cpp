// libFuzzer entry: any input text must either parse or throw ParseError; any other exception,
// a sanitizer report, a crash or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sdl/parse.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  strale::sdl::ParseOptions options;  // no library paths: #include can only fail or find nothing
  options.debug_stream = [](const std::string&) {};
  options.warning_stream = [](const std::string&) {};
  try {
    (void)strale::sdl::parse_string(text, "fuzz.pov", options);
  } catch (const strale::sdl::ParseError&) {
    // the expected outcome for malformed input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "non-ParseError exception: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "non-std exception\n");
    std::abort();
  }
  return 0;
}
