// POV-Ray 3.7's patterns that need no noise, as functions of the pattern-space point, the wave
// shapes that reshape their values, and colour-map lookup.
#pragma once

#include <cstddef>
#include <vector>

#include "math/vec.h"
#include "scene/description.h"

namespace strale::shading {

// POV-Ray's name of a pattern ("gradient", "bozo", ...).
const char* pattern_name(scene::PatternKind k);

// Whether Strale draws the pattern (the others are warned about and show their map at 0.5).
bool pattern_is_drawn(scene::PatternKind k);

// The value in [0, 1] of a continuous pattern at pattern-space point p (before the wave).
double pattern_value(scene::PatternKind k, const scene::PatternParams& q, const math::Vec3& p);

// How many entries a list pattern drawn by list_pattern_index has (0: not one of those).
int list_entry_count(scene::PatternKind k);

// Which entry of a list pattern (checker 2, brick 2, square 4, cubic 6) the point p shows.
int list_pattern_index(scene::PatternKind k, const math::Vec3& p,
                       const scene::PatternParams& q = {});

// POV-Ray's grey of a colour (pigment_pattern's value): 0.297 r + 0.589 g + 0.114 b (measured).
inline double grey_value(const scene::Color& c) {
  return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
}

// The wave a pattern uses when none is written: triangle for marble and wood, else ramp.
scene::WaveType default_wave(scene::PatternKind k);

// v * frequency + phase reduced into [0, 1.00001) as POV-Ray does (so a value of 1 stays 1), then
// the wave shape.
double apply_wave(double v, double frequency, double phase, scene::WaveType wave, double exponent);

// Where v falls in a blend map (colour, pigment, normal, texture or slope map) whose n entries
// have the ascending values value(i): blend entries lo and hi by s (lo == hi below the first
// entry and above the last). Two entries sharing a value make a step, and v at that value
// takes the lower one (measured: povray's [0, 0.1 A B] [0.1, 0.2 C D] gives B at 0.1).
struct MapSpan {
  std::size_t lo, hi;
  double s;
};
template <class Value>
MapSpan map_span(std::size_t n, double v, Value value) {
  if (n == 0 || v <= value(0)) return {0, 0, 0};
  for (std::size_t i = 1; i < n; ++i)
    if (v <= value(i)) {
      const double span = value(i) - value(i - 1);
      return {i - 1, i, span > 0 ? (v - value(i - 1)) / span : 1};
    }
  return {n - 1, n - 1, 0};
}

// POV-Ray's colour map lookup (map_span), all five channels blended.
scene::Color lookup_color_map(const std::vector<scene::ColorMapEntry>& map, double v);
// The colour map a pigment of this pattern takes when it names none: POV-Ray 3.7's own for
// agate, bozo, marble, wood, radial and mandel (measured), else empty (the grey ramp).
const std::vector<scene::ColorMapEntry>& default_color_map(scene::PatternKind k);

}  // namespace strale::shading
