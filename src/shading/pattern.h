// POV-Ray 3.7's patterns that need no noise, as functions of the pattern-space point, the wave
// shapes that reshape their values, and colour-map lookup.
#pragma once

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

// POV-Ray's colour map lookup: the first entry's colour below it, the last's above, linear
// between neighbours (all five channels), a step where two entries share a value.
scene::Color lookup_color_map(const std::vector<scene::ColorMapEntry>& map, double v);
// The colour map a pigment of this pattern takes when it names none: POV-Ray 3.7's own for
// agate, bozo, marble, wood, radial and mandel (measured), else empty (the grey ramp).
const std::vector<scene::ColorMapEntry>& default_color_map(scene::PatternKind k);

}  // namespace strale::shading
