// Helpers shared by the scene-language tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <variant>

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

// The shape of the scene's i-th object, which must be a T.
template <class T>
const T& shape(const scene::Scene& s, size_t i = 0) {
  return std::get<T>(s.objects.at(i)->shape);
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

// The first line of an error (the chain follows it).
inline std::string head(const std::string& e) {
  return e.substr(0, e.find('\n'));
}

// Parsing text as bad.pov fails at `where` (line:column) with a message containing `words`.
inline void expect_error(const std::string& text, const std::string& where,
                         const std::string& words) {
  std::string e = error_of(text);
  ASSERT_FALSE(e.empty()) << "no error for: " << text;
  EXPECT_EQ(head(e).rfind("bad.pov:" + where + ": error: ", 0), 0u) << e;
  EXPECT_NE(e.find(words), std::string::npos) << e;
}

}  // namespace strale::sdl::test
