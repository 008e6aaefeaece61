#include "functions/internal/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace strale::functions::internal {
namespace {

// A permutation of 0..255 from a Fisher-Yates shuffle driven by a 64-bit LCG (Knuth's MMIX
// constants) with a fixed seed, doubled so that lookups never wrap.
std::array<std::uint8_t, 512> make_permutation() {
  std::array<std::uint8_t, 256> p{};
  for (int i = 0; i < 256; ++i) p[i] = static_cast<std::uint8_t>(i);
  std::uint64_t state = 0x5354'5241'4c45'0001ULL;  // "STRALE" 1
  for (int i = 255; i > 0; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const int j = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(i + 1));
    std::swap(p[i], p[j]);
  }
  std::array<std::uint8_t, 512> doubled{};
  for (int i = 0; i < 512; ++i) doubled[i] = p[i & 255];
  return doubled;
}

const std::array<std::uint8_t, 512> kPerm = make_permutation();

// gradient_noise's 10th..90th percentiles are about +-0.353 (1st..99th +-0.585); these factors give
// POV-Ray's measured spreads: generator 1 +-0.33, 2 +-0.161, 3 +-0.195 (10th..90th percentile).
constexpr double kSpread1 = 0.93;
constexpr double kSpread2 = 0.456;
constexpr double kSpread3 = 0.553;

// Dot product of the offset with one of the 12 cube-edge directions (hash mod 12; 4 repeated to
// make 16 so that a 4-bit hash picks them evenly, as Perlin suggests). A table, not a switch:
// the hash is random, so a branch per corner would be mispredicted half the time.
constexpr signed char kGrad[16][3] = {{1, 1, 0},  {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                      {1, 0, 1},  {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                      {0, 1, 1},  {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                      {1, 1, 0},  {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};
double grad(int hash, double x, double y, double z) {
  const signed char* g = kGrad[hash & 15];
  return g[0] * x + g[1] * y + g[2] * z;  // exactly the sum of two signed terms
}

// A floored coordinate modulo 256, also for negative and huge ones.
int cell(double f) {
  if (std::fabs(f) < 2147483647.0) return static_cast<int>(f) & 255;
  return static_cast<int>(std::fmod(f, 256.0) + 256) & 255;
}

double fade(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}
double lerp(double t, double a, double b) {
  return a + t * (b - a);
}

}  // namespace

double gradient_noise(double x, double y, double z) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int ix = cell(fx), iy = cell(fy), iz = cell(fz);
  x -= fx, y -= fy, z -= fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const int a = kPerm[ix] + iy, aa = kPerm[a] + iz, ab = kPerm[a + 1] + iz;
  const int b = kPerm[ix + 1] + iy, ba = kPerm[b] + iz, bb = kPerm[b + 1] + iz;
  const double n = lerp(
      w,
      lerp(v, lerp(u, grad(kPerm[aa], x, y, z), grad(kPerm[ba], x - 1, y, z)),
           lerp(u, grad(kPerm[ab], x, y - 1, z), grad(kPerm[bb], x - 1, y - 1, z))),
      lerp(
          v, lerp(u, grad(kPerm[aa + 1], x, y, z - 1), grad(kPerm[ba + 1], x - 1, y, z - 1)),
          lerp(u, grad(kPerm[ab + 1], x, y - 1, z - 1), grad(kPerm[bb + 1], x - 1, y - 1, z - 1))));
  return std::clamp(n, -1.0, 1.0);
}

double noise01(double x, double y, double z, int generator) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0.5;
  const double k = generator == 1 ? kSpread1 : generator == 3 ? kSpread3 : kSpread2;
  return std::clamp(0.5 + k * gradient_noise(x, y, z), 0.0, 1.0);
}

void vturbulence(double lambda, double omega, int octaves, const double p[3], double out[3]) {
  // Offsets that move each component's field to unrelated cells (not multiples of the period).
  static constexpr double kOffset[3][3] = {
      {0, 0, 0}, {31.416, -47.853, 12.718}, {-73.291, 19.604, 58.177}};
  out[0] = out[1] = out[2] = 0;
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return;
  octaves = std::clamp(octaves, 0, 64);
  double scale = 1, weight = 1;
  for (int i = 0; i < octaves; ++i) {
    if (!std::isfinite(p[0] * scale) || !std::isfinite(p[1] * scale) ||
        !std::isfinite(p[2] * scale))
      break;  // lambda too large: no finer octave exists
    for (int c = 0; c < 3; ++c)
      out[c] += weight * gradient_noise(p[0] * scale + kOffset[c][0], p[1] * scale + kOffset[c][1],
                                        p[2] * scale + kOffset[c][2]);
    scale *= lambda;
    weight *= omega;
  }
}

}  // namespace strale::functions::internal
