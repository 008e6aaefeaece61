// Strale's own radiosity solution file (.srad): the displayed elements with their radiosities,
// for a renderer to show from any camera later. It names the meshing it came from (the element
// size and a fingerprint of the meshed scene: geometry and materials), so a solution that belongs
// to another scene, or to an edited one, is refused; a checksum refuses a damaged file.
//
// Text, one item a line: "strale radiosity solution 1", "mesh_size S", "fingerprint HEX",
// "surfaces N" and N lines "object side source", "vertices N" and N lines "x y z",
// "elements N" and N lines "surface count corner... r g b", "checksum HEX" (FNV-1a 64 of all
// bytes before that line).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gi/model.h"
#include "scene/description.h"

namespace strale::gi {

struct SolutionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SolutionFile {
  double mesh_size = 0;  // the element size mesh_scene was given
  std::uint64_t fingerprint = 0;
  Model model;  // elements as displayed (the hierarchical solver's leaves)
  std::vector<Rgb> radiosity;
};

// FNV-1a over the model's vertices, corners, surfaces and materials.
std::uint64_t fingerprint(const Model& model);

// Through a temporary name; throws std::runtime_error when it cannot write.
void write_solution(const std::string& path, const SolutionFile& solution);
// Throws SolutionError ("path:line: error: ...") for a file that is not a solution, is cut
// short, has numbers out of range or a wrong checksum.
SolutionFile read_solution(const std::string& path);
// Meshes the scene as the solution was meshed and compares fingerprints; throws SolutionError
// when they differ.
void check_solution_scene(const std::string& path, const SolutionFile& solution,
                          const scene::Scene& scene);

}  // namespace strale::gi
