// How much of a light a point sees. A point light: one shadow ray. An area light: the average
// over its size1 x size2 samples, either every sample (no `adaptive`) or POV-Ray's adaptive
// scheme: test the four corners of the grid; where they agree, their mean stands for the whole
// rectangle; where they differ, split it in four at its middle samples and recurse. `adaptive N`
// forces N splits before the corners may stand for a rectangle, and no rectangle is split below
// one sample's spacing.
#include <cmath>
#include <vector>

#include "render/tracer.h"

namespace strale::render {

using math::Vec3;
using shading::Rgb;

namespace {

// Corners closer than this (in every channel) count as agreeing.
constexpr double kAgree = 1.0 / 128;

bool agree(const Rgb& a, const Rgb& b) {
  return std::fabs(a.r - b.r) < kAgree && std::fabs(a.g - b.g) < kAgree &&
         std::fabs(a.b - b.b) < kAgree;
}

}  // namespace

Rgb Tracer::visibility(const Light& l, size_t li, const Vec3& p, uint64_t key, ThreadStats& st) {
  if (!l.is_area()) return shadow(p, l.center(p), li, st);
  const int n1 = l.size1(), n2 = l.size2();
  const Light::Axes axes = l.axes(p);
  // Each sample's transmittance, worked out once when first needed.
  thread_local std::vector<Rgb> cache;
  thread_local std::vector<char> known;
  cache.assign(size_t(n1) * n2, Rgb{});
  known.assign(size_t(n1) * n2, 0);
  auto at = [&](int i, int j) -> const Rgb& {
    size_t k = size_t(j) * n1 + i;
    if (!known[k]) {
      known[k] = 1;
      cache[k] = shadow(p, l.shadow_ray(p, axes, i, j, key), li, st);
    }
    return cache[k];
  };
  if (l.adaptive() < 0) {
    Rgb sum;
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i) sum += at(i, j);
    return sum * l.sample_weight();
  }
  // The rectangle of samples [i0, i1] x [j0, j1], `forced` splits still to make.
  auto rect = [&](auto&& self, int i0, int i1, int j0, int j1, int forced) -> Rgb {
    const Rgb &a = at(i0, j0), &b = at(i1, j0), &c = at(i0, j1), &d = at(i1, j1);
    bool can_split = i1 - i0 > 1 || j1 - j0 > 1;
    if (!can_split || (forced <= 0 && agree(a, b) && agree(a, c) && agree(a, d)))
      return (a + b + c + d) * 0.25;
    int im = i1 - i0 > 1 ? (i0 + i1) / 2 : i0, jm = j1 - j0 > 1 ? (j0 + j1) / 2 : j0;
    // A side too short to split stays whole: two halves instead of four quarters.
    if (im == i0)
      return (self(self, i0, i1, j0, jm, forced - 1) + self(self, i0, i1, jm, j1, forced - 1)) *
             0.5;
    if (jm == j0)
      return (self(self, i0, im, j0, j1, forced - 1) + self(self, im, i1, j0, j1, forced - 1)) *
             0.5;
    return (self(self, i0, im, j0, jm, forced - 1) + self(self, im, i1, j0, jm, forced - 1) +
            self(self, i0, im, jm, j1, forced - 1) + self(self, im, i1, jm, j1, forced - 1)) *
           0.25;
  };
  return rect(rect, 0, n1 - 1, 0, n2 - 1, l.adaptive());
}

}  // namespace strale::render
