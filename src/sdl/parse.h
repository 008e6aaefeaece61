// The POV-Ray 3.7 scene-language front end: reads a scene file into the plain scene description.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "functions/external.h"
#include "scene/description.h"
#include "scene/queries.h"

namespace strale::sdl {

// The renderer answers trace(), inside() and the pattern and pigment functions through these
// interfaces (scene/queries.h), which both sides see.
using GeometryQueries = scene::GeometryQueries;
using PigmentQueries = scene::PigmentQueries;

struct ParseOptions {
  std::vector<std::string> library_paths;  // +L paths in order, then Strale's own include dir last
  std::function<void(const std::string&)>
      debug_stream;  // text of #debug (exactly as POV prints it)
  std::function<void(const std::string&)>
      warning_stream;  // one "file:line:column: warning: ..." per call
  double clock = 0.0;
  bool clock_on = false;  // a clock was given (+K, Clock=): the scene's clock_on is 1
  int image_width = 640, image_height = 480;  // for the image_width/image_height keywords
  double version = 3.7;                       // +MV / Version= default
  std::shared_ptr<GeometryQueries> geometry;  // for trace() and inside(); null: they are errors
  // For pattern and pigment functions; null: such functions are declared but cannot be called.
  std::shared_ptr<PigmentQueries> pigments;
  // #fopen: files are read only below the scene's folder, write_dir and the library paths,
  // and written only in write_dir (the output image's folder; empty: no writing) unless
  // unrestricted_files is set.
  std::string write_dir;
  bool unrestricted_files = false;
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
