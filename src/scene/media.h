// Participating media as plain data: media { } with its densities (POV-Ray 3.7). A density is a
// pattern whose value picks a colour (color_map, density_map or a list of densities); several
// densities in one media multiply.
#pragma once

#include <memory>
#include <vector>

#include "scene/color.h"
#include "scene/pattern.h"

namespace strale::scene {

struct Density;
using DensityPtr = std::shared_ptr<const Density>;

struct DensityMapEntry {
  double value = 0;
  DensityPtr density;
};

struct Density : Pattern {
  Color color{1, 1, 1};             // for Solid
  std::vector<DensityPtr> entries;  // list patterns such as checker
  struct MapEntry {
    double value = 0;
    Color color;
  };
  std::vector<MapEntry> color_map;
  std::vector<DensityMapEntry> density_map;
};

// scattering { type, colour [eccentricity e] [extinction x] }
enum class ScatteringType {
  None = 0,
  Isotropic = 1,
  Mie_Haze = 2,
  Mie_Murky = 3,
  Rayleigh = 4,
  Henyey_Greenstein = 5
};

// media { } with POV-Ray 3.7's defaults (reference manual, "Media": method 3, intervals 1,
// samples 1,1, confidence 0.9, variance 1/128, ratio 0.9, jitter 0, aa_level 3,
// aa_threshold 0.1, no absorption, emission or scattering, collect on).
struct Media {
  int method = 3;
  int intervals = 1;
  int samples_min = 1, samples_max = 1;
  double confidence = 0.9, variance = 1.0 / 128, ratio = 0.9;
  double jitter = 0;
  int aa_level = 3;
  double aa_threshold = 0.1;
  Color absorption{0, 0, 0}, emission{0, 0, 0};
  ScatteringType scattering = ScatteringType::None;
  Color scattering_color{0, 0, 0};
  double eccentricity = 0, extinction = 1;  // eccentricity: Henyey-Greenstein only
  bool collect = true;                      // collect off: no light from the media's scattering
  std::vector<DensityPtr> density;          // multiplied together; empty: a constant 1
  // Every transform written in the media, in order. As in POV-Ray, a transform moves the
  // densities written before it; those already carry it in their own Pattern::transform.
  Transform transform;
  SourceLocation where;
};
using MediaPtr = std::shared_ptr<const Media>;

}  // namespace strale::scene
