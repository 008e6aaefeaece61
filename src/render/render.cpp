#include "render/render.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "render/build.h"
#include "render/gamma.h"
#include "render/sampling.h"
#include "render/tracer.h"
#include "util/big_stack.h"

namespace strale::render {

namespace {

using shading::Rgb;

struct Region {
  int x0, x1, y0, y1;
};

// Runs body(row, tracer, stats) for every row of the region over `threads` workers. Rows are
// handed out by an atomic counter; each row's result depends only on the row, so the image is
// the same for any thread count.
template <class Body>
void parallel_rows(const Region& r, int threads, const RenderScene& scene,
                   std::vector<ThreadStats>& stats, const std::function<void()>& row_done,
                   Body&& body) {
  std::atomic<int> next{r.y0};
  auto worker = [&](int id) {
    Tracer tracer(scene);
    for (;;) {
      int y = next.fetch_add(1);
      if (y >= r.y1) break;
      body(y, tracer, stats[id]);
      row_done();
    }
  };
  if (threads <= 1) {
    worker(0);
    return;
  }
  // Big stacks: tracing recurses once per level of CSG nesting, which scenes choose.
  std::vector<util::BigStackThread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back([&worker, i] { worker(i); });
  for (auto& t : pool) t.join();
}

}  // namespace

image::Image render(const scene::Scene& scene, const RenderOptions& opt, RenderStats* stats) {
  const int W = std::max(1, opt.width), H = std::max(1, opt.height);
  image::Image img(W, H);
  Region reg{std::clamp(opt.first_col, 0, W), opt.end_col < 0 ? W : std::clamp(opt.end_col, 0, W),
             std::clamp(opt.first_row, 0, H), opt.end_row < 0 ? H : std::clamp(opt.end_row, 0, H)};
  if (reg.x0 > 0 || reg.y0 > 0 || reg.x1 < W || reg.y1 < H) {
    // Outside a sub-region: transparent black.
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) img.at(x, y) = {0, 0, 0, 0};
  }
  if (reg.x0 >= reg.x1 || reg.y0 >= reg.y1) return img;

  std::unique_ptr<RenderScene> rs = build_scene(scene, opt.warning);
  rs->output_alpha = opt.output_alpha;
  int threads =
      opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<ThreadStats> tstats(static_cast<size_t>(threads));

  const int rw = reg.x1 - reg.x0, rh = reg.y1 - reg.y0;
  // The image holds working-space colours until a row is final, then its encoded values.
  auto put = [&](int x, int y, const Rgb& c, double a) {
    img.at(x, y) = {float(c.r), float(c.g), float(c.b), float(a)};
  };

  const bool aa = opt.antialias && opt.aa_depth >= 1;
  const int passes_rows = rh * (aa ? 2 : 1);
  std::mutex progress_mutex;
  int rows_done = 0;
  std::function<void()> row_done = [&] {
    if (!opt.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    opt.progress(++rows_done, passes_rows);
  };

  auto sample = [&](Tracer& tr, ThreadStats& st, double px, double py) {
    double u, v;
    CameraModel::pixel_to_uv(px, py, W, H, u, v);
    return tr.trace(rs->camera.ray(u, v), 1, 1.0, st);
  };

  OutputGamma gamma(working_gamma(scene), opt.file_gamma);
  const OutputGamma::Table encode([&](double v) { return gamma.encode(v); });
  const double inv_aa_gamma = opt.aa_gamma > 0 ? 1 / opt.aa_gamma : 1;
  const OutputGamma::Table aa_key(
      [&](double v) { return std::pow(gamma.to_linear(v), inv_aa_gamma); });
  auto write_row = [&](int y) {
    for (int x = reg.x0; x < reg.x1; ++x) {
      image::Rgba& px = img.at(x, y);
      if (opt.output_alpha) {
        // Straight (unassociated) alpha in the file, as PNG defines it.
        px.a = std::clamp(px.a, 0.f, 1.f);
        float k = px.a > 0 ? 1 / px.a : 0;
        px.r *= k;
        px.g *= k;
        px.b *= k;
      } else {
        px.a = 1;
      }
      px.r = float(encode(px.r));
      px.g = float(encode(px.g));
      px.b = float(encode(px.b));
    }
  };

  // Pass 1: one ray through each pixel centre.
  parallel_rows(reg, threads, *rs, tstats, row_done, [&](int y, Tracer& tr, ThreadStats& st) {
    for (int x = reg.x0; x < reg.x1; ++x) {
      TraceResult r = sample(tr, st, x + 0.5, y + 0.5);
      put(x, y, r.color, r.alpha);
    }
    if (!aa) write_row(y);
  });

  long long supersampled = 0;
  if (aa) {
    // POV-Ray's method 1: a pixel differing from its left or upper neighbour by more than the
    // threshold is supersampled, and so is that neighbour. Colours are compared clipped to
    // [0, 1] and encoded with the antialiasing gamma, by the sum of the channel differences.
    std::vector<uint8_t> mark(size_t(rw) * size_t(rh), 0);
    auto idx = [&](int x, int y) { return size_t(y - reg.y0) * size_t(rw) + size_t(x - reg.x0); };
    std::vector<std::array<float, 3>> prev(rw), cur(rw);
    for (int y = reg.y0; y < reg.y1; ++y) {
      for (int x = reg.x0; x < reg.x1; ++x) {
        const image::Rgba& p = img.at(x, y);
        cur[x - reg.x0] = {float(aa_key(p.r)), float(aa_key(p.g)), float(aa_key(p.b))};
      }
      auto diff = [](const std::array<float, 3>& a, const std::array<float, 3>& b) {
        return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]);
      };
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
    parallel_rows(reg, threads, *rs, tstats, row_done, [&](int y, Tracer& tr, ThreadStats& st) {
      for (int x = reg.x0; x < reg.x1; ++x) {
        if (!mark[idx(x, y)]) continue;
        // The centre sample from pass 1 is averaged in with the n x n new ones.
        const image::Rgba& p = img.at(x, y);
        Rgb sum{p.r, p.g, p.b};
        double asum = p.a;
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < n; ++k) {
            double dx, dy;
            subsample_offset(x, y, k, j, n, jitter, dx, dy);
            TraceResult r = sample(tr, st, x + dx, y + dy);
            sum += r.color;
            asum += r.alpha;
          }
        double inv = 1.0 / (n * n + 1);
        put(x, y, sum * inv, asum * inv);
      }
      write_row(y);
    });
    for (uint8_t m : mark) supersampled += m;
  }

  if (stats) {
    ThreadStats all;
    for (const auto& s : tstats) all.add(s);
    RenderStats& out = *stats;
    out = RenderStats{};
    out.pixels = (long long)(reg.x1 - reg.x0) * (reg.y1 - reg.y0);
    out.samples = supersampled * (long long)opt.aa_depth * opt.aa_depth;
    out.rays = all.rays;
    out.shadow_rays = all.shadow_rays;
    out.shadow_hits = all.shadow_hits;
    out.reflected_rays = all.reflected;
    out.refracted_rays = all.refracted;
    out.max_level_reached = all.max_level;
    for (int k = 0; k < int(shapes::ShapeKind::Count); ++k) {
      if (all.tests.tests[k] == 0) continue;
      out.shape_tests.push_back(
          {shapes::shape_kind_name(shapes::ShapeKind(k)), all.tests.tests[k], all.tests.hits[k]});
    }
    out.bbox_tests = all.tests.bbox_tests;
  }
  return img;
}

}  // namespace strale::render
