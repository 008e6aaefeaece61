// POV-Ray 3.7's noise-based patterns (agate, bozo, bumps, cells, crackle, dents, granite, marble,
// ripples, spotted, waves, wood, wrinkles) on POV-Ray's own noise (functions/internal/noise.h),
// as measured against povray (scripts/noise-pattern-probe.py; docs/textures.md, "Noise patterns").
#pragma once

#include "math/vec.h"
#include "scene/pattern.h"

namespace strale::shading {

using math::Vec3;

// What a noise pattern reads besides its parameters: the noise generator (1, 2 or 3; the
// pattern's own or the scene's) and the pattern's turbulence settings (agate, marble and wood use
// them themselves), frequency and phase (ripples and waves take them into their waves).
struct NoiseSettings {
  int generator = 2;
  Vec3 turbulence;
  int octaves = 6;
  double omega = 0.5, lambda = 2;
  double frequency = 1, phase = 0;
  // From a pattern; `global_generator` is the scene's noise_generator (used when the pattern's is
  // 0).
  static NoiseSettings of(const scene::Pattern& p, int global_generator);
};

// Whether k is one of the patterns below.
bool is_noise_pattern(scene::PatternKind k);

// Whether the pattern takes the turbulence modifier itself instead of moving the point by it
// (marble adds amount.x times the scalar turbulence to x, wood moves x to x + sin(2 pi amount.x
// (x + vturbulence(p).x)) and y likewise; measured).
bool takes_own_turbulence(scene::PatternKind k);


// The value of a noise pattern at pattern-space point p (after warps), before the wave.
double noise_pattern_value(scene::PatternKind k, const scene::PatternParams& q,
                           const NoiseSettings& s, const Vec3& p);

// POV-Ray's scalar turbulence (agate, marble): with n = turbulence_noise on the pattern's
// generator (noise.h), clamp(n(p), 0, 1) + sum over octaves i = 1 .. octaves-1 of
// omega^i n(lambda^i p), omega and lambda in single precision (measured to 1e-14).
double scalar_turbulence(const Vec3& p, int octaves, double omega, double lambda, int generator);

}  // namespace strale::shading
