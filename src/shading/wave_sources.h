// The sources POV-Ray 3.7's ripples and waves radiate from, each with its waves' frequency
// factor, measured from povray's normals with number_of_waves 1..10
// (tests/normal_probes/fit_wave_sources.py: each fit leaves a squared error of 7e-8 over 1800
// slopes). They lie on the unit sphere. The normals use the first number_of_waves of them, the
// patterns all ten (measured: number_of_waves leaves the pattern as it is).
#pragma once

#include "math/vec.h"

namespace strale::shading {

struct WaveSource {
  math::Vec3 centre;
  double frequency;  // waves only
};

inline constexpr WaveSource kWaveSources[] = {
    {{-0.60438, 0.49206, -0.62658}, 0.91912},  {{-0.55257, -0.24607, -0.79631}, 0.96004},
    {{-0.44455, 0.62333, 0.64330}, 0.43317},   {{0.49658, 0.66895, 0.55309}, 0.70930},
    {{-0.06438, -0.80595, -0.58847}, 0.68919}, {{0.24619, -0.91455, -0.32091}, 0.99145},
    {{-0.66609, -0.59188, -0.45388}, 0.78297}, {{-0.52049, -0.38601, -0.76163}, 0.40067},
    {{0.13794, -0.70464, -0.69602}, 0.22967},  {{0.56490, 0.72205, -0.39945}, 0.16851},
};
inline constexpr int kMeasuredWaveSources = 10;

}  // namespace strale::shading
