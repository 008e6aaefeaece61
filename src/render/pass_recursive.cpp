// POV-Ray's antialiasing method 2 (+AM2), measured against povray's sample counts: with
// Antialias_Depth n a pixel is split at most n - 1 times, into a (2^(n-1) + 1)^2 grid whose
// corners it shares with its neighbours and whose inner points are its own.
#include <array>
#include <cmath>

#include "render/frame.h"
#include "render/sampling.h"

namespace strale::render {

namespace {

struct Sample {
  shading::Rgb color;
  double alpha = 1;
  std::array<double, 3> key{};  // clipped, aa-gamma encoded: what the threshold compares
};

}  // namespace

void recursive_pass(Frame& f) {
  const Region& reg = f.region;
  const RenderOptions& opt = f.options;
  const int levels = std::clamp(opt.aa_depth, 1, 9) - 1;
  const double jitter = opt.jitter ? opt.jitter_amount : 0;
  auto make = [&](const TraceResult& r) {
    Sample s{r.color, r.alpha, {}};
    const double c[3] = {r.color.r, r.color.g, r.color.b};
    for (int k = 0; k < 3; ++k) s.key[k] = f.aa_key(std::clamp(c[k], 0.0, 1.0));
    return s;
  };
  auto differ = [&](const Sample& a, const Sample& b) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::fabs(a.key[k] - b.key[k]);
    return d > opt.aa_threshold;
  };
  // The rays through the pixel corners, shared by the pixels that meet there.
  const int cw = reg.width() + 1;
  std::vector<Sample> corners(size_t(cw) * size_t(reg.height() + 1));
  f.parallel_rows(reg.y0, reg.y1 + 1, [&](int y, Tracer& tr, ThreadStats& st) {
    for (int x = reg.x0; x <= reg.x1; ++x)
      corners[size_t(y - reg.y0) * cw + size_t(x - reg.x0)] = make(f.sample(tr, st, x, y));
  });
  std::vector<long long> extra(size_t(f.threads), 0);
  f.parallel_rows([&](int y, Tracer& tr, ThreadStats& st) {
    long long& traced = extra[size_t(&st - f.stats.data())];
    for (int x = reg.x0; x < reg.x1; ++x) {
      auto corner = [&](int dx, int dy) -> const Sample& {
        return corners[size_t(y + dy - reg.y0) * cw + size_t(x + dx - reg.x0)];
      };
      // A new point of the pixel, jittered within its cell.
      auto point = [&](double u, double v, double cell, int id) {
        ++traced;
        double du = 0, dv = 0;
        if (jitter > 0) {
          uint64_t key = (uint64_t(uint32_t(y)) << 32 | uint32_t(x)) * 0x100000001b3ull +
                         uint64_t(id) * 0x9e3779b97f4a7c15ull;
          du = (unit_random(key) - 0.5) * jitter * cell;
          dv = (unit_random(key ^ 0xa5a5a5a5a5a5a5a5ull) - 0.5) * jitter * cell;
        }
        return make(f.sample(tr, st, x + u + du, y + v + dv));
      };
      // The square [u, u + size] x [v, v + size] of the pixel with corners a b (top) c d.
      auto square = [&](auto&& self, double u, double v, double size, const Sample& a,
                        const Sample& b, const Sample& c, const Sample& d, int level,
                        int id) -> Sample {
        bool split = level < levels && (differ(a, b) || differ(a, c) || differ(a, d) ||
                                        differ(b, c) || differ(b, d) || differ(c, d));
        if (!split) {
          Sample m;
          m.color = (a.color + b.color + c.color + d.color) * 0.25;
          m.alpha = (a.alpha + b.alpha + c.alpha + d.alpha) * 0.25;
          return m;
        }
        double h = size / 2;
        int k = id * 8;
        Sample top = point(u + h, v, h, k + 1), left = point(u, v + h, h, k + 2),
               mid = point(u + h, v + h, h, k + 3), right = point(u + size, v + h, h, k + 4),
               bottom = point(u + h, v + size, h, k + 5);
        Sample q[4] = {self(self, u, v, h, a, top, left, mid, level + 1, k + 1),
                       self(self, u + h, v, h, top, b, mid, right, level + 1, k + 2),
                       self(self, u, v + h, h, left, mid, c, bottom, level + 1, k + 3),
                       self(self, u + h, v + h, h, mid, right, bottom, d, level + 1, k + 4)};
        Sample m;
        m.alpha = 0;
        for (const Sample& s : q) {
          m.color += s.color * 0.25;
          m.alpha += s.alpha * 0.25;
        }
        return m;
      };
      Sample px = square(square, 0, 0, 1, corner(0, 0), corner(1, 0), corner(0, 1),
                         corner(1, 1), 0, 0);
      f.put(x, y, px.color, px.alpha);
    }
    f.finish_row(y);
  });
  for (long long e : extra) f.supersamples += e;
}

}  // namespace strale::render
