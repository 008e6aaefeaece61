// POV-Ray 3.7's spiral1, spiral2 and quilted patterns, measured against povray through
// pattern-function probes (tests/pattern_probes/spiral*.pov, quilted*.pov,
// scripts/pattern-probe.py).
#pragma once

#include "math/vec.h"
#include "scene/pattern.h"

namespace strale::shading {

// spiral1 N at pattern-space point p: the distance from the z axis, plus N turns of the angle
// about it (0 towards -y, a quarter towards +x), plus z, wrapped into [0, 1]. Its default wave
// is the triangle (default_wave).
double spiral1_value(const scene::PatternParams& q, const math::Vec3& p);

// spiral2 N: tri(frac(r)) + tri(frac(spiral1's sum)), tri the triangle wave, wrapped the same
// way (measured along r, z and the angle: slopes of 2 and 4 with flat bands where the two
// triangles cancel). Its default wave is the triangle too.
double spiral2_value(const scene::PatternParams& q, const math::Vec3& p);

// quilted [control0 a] [control1 b]: v the offset from the centre of p's unit cell, s = 2 |v|;
// abs((|v|_1 / |v|) (s^4 + 3a s^2 (2 - s)^2 + 3b s^3 (2 - s)) / (24 sqrt 3)), wrapped as above
// (measured: along the axes, the face and space diagonals and (2, 1, 0), for controls 0 to 2).
double quilted_value(const scene::PatternParams& q, const math::Vec3& p);

}  // namespace strale::shading
