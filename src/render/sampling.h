// Deterministic sub-pixel positions for antialiasing: a jittered n x n grid whose random offsets
// depend only on the pixel and the sub-sample, never on the thread that renders them.
#pragma once

#include <cstdint>

namespace strale::render {

inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from a key.
inline double unit_random(uint64_t key) {
  return double(mix64(key) >> 11) * 0x1.0p-53;
}

// Offset inside pixel (x, y) of sub-sample (i, j) of an n x n grid, jitter in [0, 1] of a cell.
inline void subsample_offset(int x, int y, int i, int j, int n, double jitter, double& dx,
                             double& dy) {
  uint64_t key = (uint64_t(uint32_t(y)) << 32 | uint32_t(x)) * 0x100000001b3ull +
                 uint64_t(j * n + i) * 0x9e3779b97f4a7c15ull;
  double rx = unit_random(key) - 0.5, ry = unit_random(key ^ 0xa5a5a5a5a5a5a5a5ull) - 0.5;
  dx = (i + 0.5 + jitter * rx) / n;
  dy = (j + 0.5 + jitter * ry) / n;
}

}  // namespace strale::render
