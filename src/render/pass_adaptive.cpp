// POV-Ray's antialiasing method 1 (and the plain one ray per pixel without antialiasing).
#include <array>
#include <cmath>
#include <cstdint>

#include "render/frame.h"
#include "render/sampling.h"

namespace strale::render {

void adaptive_pass(Frame& f) {
  const Region& reg = f.region;
  const RenderOptions& opt = f.options;
  const bool aa = opt.antialias && opt.aa_depth >= 1;
  // Pass 1: one ray through each pixel centre.
  f.parallel_rows([&](int y, Tracer& tr, ThreadStats& st) {
    for (int x = reg.x0; x < reg.x1; ++x) {
      TraceResult r = f.sample(tr, st, x + 0.5, y + 0.5);
      f.put(x, y, r.color, r.alpha);
    }
    if (!aa) f.finish_row(y);
  });
  if (!aa) return;

  // A pixel differing from its left or upper neighbour by more than the threshold is
  // supersampled, and so is that neighbour. Colours are compared clipped to [0, 1] and encoded
  // with the antialiasing gamma, by the sum of the channel differences.
  const int rw = reg.width(), rh = reg.height();
  std::vector<uint8_t> mark(size_t(rw) * size_t(rh), 0);
  auto idx = [&](int x, int y) { return size_t(y - reg.y0) * size_t(rw) + size_t(x - reg.x0); };
  std::vector<std::array<float, 3>> prev(rw), cur(rw);
  auto diff = [](const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]);
  };
  for (int y = reg.y0; y < reg.y1; ++y) {
    for (int x = reg.x0; x < reg.x1; ++x) {
      const image::Rgba& p = f.image.at(x, y);
      cur[x - reg.x0] = {float(f.aa_key(p.r)), float(f.aa_key(p.g)), float(f.aa_key(p.b))};
    }
    for (int x = reg.x0; x < reg.x1; ++x) {
      size_t c = size_t(x - reg.x0);
      if (x > reg.x0 && diff(cur[c], cur[c - 1]) > opt.aa_threshold)
        mark[idx(x, y)] = mark[idx(x - 1, y)] = 1;
      if (y > reg.y0 && diff(cur[c], prev[c]) > opt.aa_threshold)
        mark[idx(x, y)] = mark[idx(x, y - 1)] = 1;
    }
    std::swap(prev, cur);
  }
  const int n = std::clamp(opt.aa_depth, 1, 9);
  const double jitter = opt.jitter ? opt.jitter_amount : 0;
  f.parallel_rows([&](int y, Tracer& tr, ThreadStats& st) {
    for (int x = reg.x0; x < reg.x1; ++x) {
      if (!mark[idx(x, y)]) continue;
      // The centre sample from pass 1 is averaged in with the n x n new ones.
      const image::Rgba& p = f.image.at(x, y);
      shading::Rgb sum{p.r, p.g, p.b};
      double asum = p.a;
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          double dx, dy;
          subsample_offset(x, y, k, j, n, jitter, dx, dy);
          TraceResult r = f.sample(tr, st, x + dx, y + dy);
          sum += r.color;
          asum += r.alpha;
        }
      double inv = 1.0 / (n * n + 1);
      f.put(x, y, sum * inv, asum * inv);
    }
    f.finish_row(y);
  });
  long long marked = 0;
  for (uint8_t m : mark) marked += m;
  f.supersamples = marked * n * n;
}

}  // namespace strale::render
