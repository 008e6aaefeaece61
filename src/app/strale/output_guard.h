// Keeps the image off the files a render reads: `strale Ex3.pov +OEx3.pov` must never replace the
// scene, an include, an image it maps or an INI file with a PNG.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace strale::app {

// The first of `inputs` that `output` names (the same path, or the same file through a link),
// if any. "-" (standard output) names no file.
std::optional<std::string> output_overwrites(const std::string& output,
                                             const std::vector<std::string>& inputs);

// Why the image cannot be written to `output` at all (its folder is missing or is not a
// folder, or `output` is a folder), checked before the scene is parsed; nothing if it can.
std::optional<std::string> output_folder_problem(const std::string& output);

}  // namespace strale::app
