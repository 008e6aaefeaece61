// The POV-Ray 3.7 scene-language front end: reads a scene file into the plain scene description.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/description.h"

namespace strale::sdl {

struct ParseOptions {
  std::vector<std::string> library_paths;  // +L paths in order, then Strale's own include dir last
  std::function<void(const std::string&)>
      debug_stream;  // text of #debug (exactly as POV prints it)
  std::function<void(const std::string&)>
      warning_stream;  // one "file:line:column: warning: ..." per call
  double clock = 0.0;
  int image_width = 640, image_height = 480;  // for the image_width/image_height keywords
  double version = 3.7;                       // +MV / Version= default
};

// Thrown for every error in the scene. what() is the full text a person reads:
// "file:line:column: error: message" followed by lines naming the include/macro chain if any.
struct ParseError : std::runtime_error {
  scene::SourceLocation where;
  using std::runtime_error::runtime_error;
};

scene::Scene parse_file(const std::string& path, const ParseOptions& options);
scene::Scene parse_string(const std::string& text, const std::string& display_name,
                          const ParseOptions& options);

// Strale's own include folder (share/strale/include) as found at build time or beside the
// executable once installed; empty when neither exists.
std::string default_include_dir();

}  // namespace strale::sdl
