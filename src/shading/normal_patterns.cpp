#include "shading/normal_patterns.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "functions/internal/noise.h"
#include "shading/wave_sources.h"

namespace strale::shading {

namespace {

using math::Vec3;
using scene::PatternKind;
constexpr double kTwoPi = 2 * std::numbers::pi;

// A hash to [0, 1) for the wave sources and facets' cells.
double hash01(uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return double(x >> 11) * 0x1.0p-53;
}


Vec3 cell_random(long long i, long long j, long long k, uint64_t salt) {
  uint64_t h = uint64_t(i) * 0x9E3779B97F4A7C15ULL ^ uint64_t(j) * 0xC2B2AE3D27D4EB4FULL ^
               uint64_t(k) * 0x165667B19E3779F9ULL ^ salt;
  return {hash01(h), hash01(h + 1), hash01(h + 2)};
}

// facets coords: flat facets on the cells of a jittered lattice (crackle's cells): every point
// takes its nearest cell's random tilt.
Vec3 facets_coords(const Vec3& p, double coords) {
  Vec3 q = p * (1 / coords);
  long long bx = (long long)std::floor(q.x), by = (long long)std::floor(q.y),
            bz = (long long)std::floor(q.z);
  double best = 1e300;
  Vec3 tilt;
  for (long long i = bx - 1; i <= bx + 1; ++i)
    for (long long j = by - 1; j <= by + 1; ++j)
      for (long long k = bz - 1; k <= bz + 1; ++k) {
        Vec3 c = Vec3{double(i), double(j), double(k)} + cell_random(i, j, k, 17);
        double d = length_squared(q - c);
        if (d < best) {
          best = d;
          tilt = cell_random(i, j, k, 91) * 2.0 - Vec3{1, 1, 1};
        }
      }
  return tilt;
}

// facets size: the normal snapped to the nearest of a perturbed grid of directions (spacing
// `size`), as POV-Ray's manual describes; returns the change from n to the snapped normal.
Vec3 facets_size(const Vec3& n, double size) {
  if (size <= 0) return {};
  Vec3 q = n * (1 / size);
  long long bx = (long long)std::floor(q.x), by = (long long)std::floor(q.y),
            bz = (long long)std::floor(q.z);
  double best = 1e300;
  Vec3 snapped = n;
  for (long long i = bx; i <= bx + 1; ++i)
    for (long long j = by; j <= by + 1; ++j)
      for (long long k = bz; k <= bz + 1; ++k) {
        Vec3 c = Vec3{double(i), double(j), double(k)} +
                 (cell_random(i, j, k, 5) - Vec3{0.5, 0.5, 0.5}) * 0.5;
        double d = length_squared(q - c);
        if (d < best) best = d, snapped = c * size;
      }
  double len = length(snapped);
  return len > 0 ? snapped * (1 / len) - n : Vec3{};
}

}  // namespace

bool has_normal_function(PatternKind k) {
  switch (k) {
    case PatternKind::Bumps:
    case PatternKind::Dents:
    case PatternKind::Wrinkles:
    case PatternKind::Ripples:
    case PatternKind::Waves:
    case PatternKind::Quilted:
    case PatternKind::Facets:
      return true;
    default:
      return false;
  }
}

Vec3 normal_function(PatternKind k, const Vec3& p, const Vec3& n, const NormalFunctionParams& q) {
  switch (k) {
    case PatternKind::Bumps:
    case PatternKind::Dents: {
      // Measured (tests/normal_probes/fit_noise_normals.py, to the probe's 3e-6): bumps adds
      // POV-Ray's vector noise (DNoise, the same for every noise_generator), dents the same
      // times the cube of the generator's scalar noise.
      double d[3];
      functions::internal::dnoise(p.x, p.y, p.z, d);
      double w = 1;
      if (k == PatternKind::Dents) {
        const double s = functions::internal::noise01(p.x, p.y, p.z, q.noise_generator);
        w = s * s * s;
      }
      return Vec3{d[0], d[1], d[2]} * w;
    }
    case PatternKind::Wrinkles: {
      // Measured (tests/normal_probes/fit_wrinkles.py, a regression on DNoise's octaves): ten
      // octaves of the vector noise's absolute values, each at twice the frequency and half
      // the weight; all positive, so wrinkles tilt every surface the same way.
      Vec3 sum;
      double scale = 1;
      for (int i = 0; i < 10; ++i, scale *= 0.5) {
        double d[3];
        const double f = 1 / scale;
        functions::internal::dnoise(p.x * f, p.y * f, p.z * f, d);
        sum += Vec3{std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])} * scale;
      }
      return sum;
    }
    case PatternKind::Ripples:
    case PatternKind::Waves: {
      // Measured: each source adds its unit direction to p times sin(2 pi (F r + phase)) for
      // ripples, times sin(2 pi (f F r + phase)) / f for waves (f the source's own factor, F
      // the frequency); the sum is divided by the number of sources.
      const bool ripples = k == PatternKind::Ripples;
      const int n = std::clamp(q.number_of_waves, 1, kMeasuredWaveSources);
      Vec3 sum;
      for (int i = 0; i < n; ++i) {
        const WaveSource& s = kWaveSources[i];
        Vec3 d = p - s.centre;
        double r = length(d);
        if (r < 1e-12) continue;
        double f = ripples ? q.frequency : q.frequency * s.frequency;
        double w = std::sin(kTwoPi * (r * f + q.phase));
        sum += d * ((ripples ? w : w / s.frequency) / r);
      }
      return sum * (1.0 / n);
    }
    case PatternKind::Quilted: {
      // A cushion per unit cube (measured, tests/normal_probes/fit_quilted.py): the offset from
      // the cube's centre times 2/sqrt(3) B(|offset|), B the cubic Bezier curve through 0,
      // control0, control1 and 1 (squared error of the slopes 4e-7 over 5760 points).
      const Vec3 d = p - Vec3{std::floor(p.x) + 0.5, std::floor(p.y) + 0.5, std::floor(p.z) + 0.5};
      const double t = length(d), u = 1 - t;
      const double b = 3 * q.control0 * t * u * u + 3 * q.control1 * t * t * u + t * t * t;
      return d * (2 / std::sqrt(3.0) * b);
    }
    case PatternKind::Facets:
      return q.facets_coords > 0 ? facets_coords(p, q.facets_coords) * 0.5
                                 : facets_size(n, q.facets_size);
    default:
      return {};
  }
}

}  // namespace strale::shading
