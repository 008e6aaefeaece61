// Helpers shared by the scene-language tests.
#pragma once

#include <string>

#include "sdl/parse.h"

namespace strale::sdl::test {

inline ParseOptions options(std::string* debug = nullptr, std::string* warnings = nullptr) {
  ParseOptions o;
  o.library_paths.push_back(STRALE_SDL_TEST_DIR "/../../share/strale/include");
  if (debug) o.debug_stream = [debug](const std::string& s) { *debug += s; };
  if (warnings) o.warning_stream = [warnings](const std::string& s) { *warnings += s + "\n"; };
  return o;
}

inline scene::Scene parse(const std::string& text, std::string* debug = nullptr) {
  return parse_string(text, "test.pov", options(debug));
}

// The error text of parsing text, or "" when it parses.
inline std::string error_of(const std::string& text, const std::string& name = "bad.pov") {
  try {
    parse_string(text, name, options());
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace strale::sdl::test
