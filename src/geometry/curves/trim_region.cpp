#include "geometry/curves/trim_region.h"

#include <algorithm>
#include <cmath>

namespace strale::curves {

double loop_area(const TrimLoop& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

namespace {

struct Edge {
  Vec2 a, b;  // a.x < b.x
  int dir;    // +1 if the loop runs towards +u here
};

struct Crossing {
  double y0, y1;  // heights at the slab's left and right side
  int dir;
};

double height(const Edge& e, double x) {
  const double t = (x - e.a.x) / (e.b.x - e.a.x);
  return e.a.y + (e.b.y - e.a.y) * t;
}

// Clips a convex polygon to y >= lo (keep_above) or y <= hi.
void clip_y(std::vector<Vec2>& poly, double level, bool keep_above) {
  std::vector<Vec2> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    const bool pin = keep_above ? p.y >= level : p.y <= level;
    const bool qin = keep_above ? q.y >= level : q.y <= level;
    if (pin) out.push_back(p);
    if (pin != qin) {
      const double t = (level - p.y) / (q.y - p.y);
      out.push_back({p.x + (q.x - p.x) * t, level});
    }
  }
  poly = std::move(out);
}

void emit_fan(const std::vector<Vec2>& poly, std::vector<UvTriangle>& out) {
  for (size_t i = 1; i + 1 < poly.size(); ++i) {
    const Vec2 &a = poly[0], &b = poly[i], &c = poly[i + 1];
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (area > 1e-300) out.push_back({a, b, c});
  }
}

// The trapezoid between two crossings of slab [x0, x1], cut into the grid rows.
void emit_trapezoid(double x0, double x1, const Crossing& lo, const Crossing& hi,
                    std::span<const double> vs, std::vector<UvTriangle>& out) {
  const double ymin = std::min(lo.y0, lo.y1), ymax = std::max(hi.y0, hi.y1);
  auto row = std::upper_bound(vs.begin(), vs.end(), ymin);
  size_t r = row == vs.begin() ? 0 : static_cast<size_t>(row - vs.begin()) - 1;
  for (; r + 1 < vs.size() && vs[r] < ymax; ++r) {
    std::vector<Vec2> poly = {{x0, lo.y0}, {x1, lo.y1}, {x1, hi.y1}, {x0, hi.y0}};
    clip_y(poly, vs[r], true);
    if (poly.size() >= 3) clip_y(poly, vs[r + 1], false);
    if (poly.size() >= 3) emit_fan(poly, out);
  }
}

}  // namespace

std::vector<UvTriangle> triangulate_trimmed(const std::vector<TrimLoop>& loops_in,
                                            std::span<const double> us,
                                            std::span<const double> vs) {
  std::vector<UvTriangle> out;
  if (us.size() < 2 || vs.size() < 2) return out;
  const double u0 = us.front(), u1 = us.back(), v0 = vs.front(), v1 = vs.back();
  std::vector<TrimLoop> loops;
  double total = 0;
  for (const TrimLoop& l : loops_in) {
    if (l.size() < 3) continue;
    TrimLoop c;
    for (const Vec2& p : l) c.push_back({std::clamp(p.x, u0, u1), std::clamp(p.y, v0, v1)});
    total += loop_area(c);
    loops.push_back(std::move(c));
  }
  // Only holes (or nothing): the domain boundary is the outer loop.
  if (loops.empty() || total < 0) loops.push_back({{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}});

  std::vector<Edge> edges;
  std::vector<double> xs(us.begin(), us.end());
  for (const TrimLoop& l : loops)
    for (size_t i = 0; i < l.size(); ++i) {
      const Vec2& p = l[i];
      const Vec2& q = l[(i + 1) % l.size()];
      xs.push_back(p.x);
      if (p.x == q.x) continue;  // vertical edges bound no slab
      edges.push_back(p.x < q.x ? Edge{p, q, +1} : Edge{q, p, -1});
    }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.a.x < b.a.x; });

  std::vector<Crossing> cross;
  for (size_t s = 0; s + 1 < xs.size(); ++s) {
    const double x0 = xs[s], x1 = xs[s + 1];
    if (!(x1 > x0)) continue;
    cross.clear();
    for (const Edge& e : edges) {
      if (e.a.x > x0) break;  // sorted by left end: the rest start further right
      if (e.b.x < x1) continue;
      cross.push_back({height(e, x0), height(e, x1), e.dir});
    }
    std::sort(cross.begin(), cross.end(),
              [](const Crossing& a, const Crossing& b) { return a.y0 + a.y1 < b.y0 + b.y1; });
    // Walk upwards: the winding number is the sum of directions of the edges below.
    int winding = 0;
    size_t start = 0;
    for (size_t i = 0; i < cross.size(); ++i) {
      const int before = winding;
      winding += cross[i].dir;
      if (before <= 0 && winding > 0) start = i;
      if (before > 0 && winding <= 0) emit_trapezoid(x0, x1, cross[start], cross[i], vs, out);
    }
  }
  return out;
}

}  // namespace strale::curves
