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

double height(const Edge& e, double x) {
  const double t = (x - e.a.x) / (e.b.x - e.a.x);
  return e.a.y + (e.b.y - e.a.y) * t;
}

// A line across a slab, given by its heights at the slab's two sides.
struct Level {
  double y0, y1;
};

void emit_quad(double x0, double x1, const Level& lo, const Level& hi,
               std::vector<UvTriangle>& out) {
  const Vec2 p[4] = {{x0, lo.y0}, {x1, lo.y1}, {x1, hi.y1}, {x0, hi.y0}};
  for (int i = 1; i + 1 < 4; ++i) {
    const Vec2 &a = p[0], &b = p[i], &c = p[i + 1];
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (area > 1e-300) out.push_back({a, b, c});
  }
}

// One grid cell [x0, x1] x [y0, y1], with the loop edges that overlap its column.
void triangulate_cell(double cx0, double cx1, double y0, double y1,
                      const std::vector<const Edge*>& column,
                      const std::vector<const Edge*>& verticals, std::vector<double>& xs,
                      std::vector<Level>& cross, std::vector<int>& dirs,
                      std::vector<UvTriangle>& out) {
  // Slab sides: the cell's sides, loop vertices inside the cell, and where edges cross the
  // cell's bottom and top. Within a slab every edge piece inside the cell is straight and
  // spans the slab, so the pieces are ordered by height.
  xs.assign({cx0, cx1});
  for (const Edge* e : column) {
    for (const Vec2& v : {e->a, e->b})
      if (v.x > cx0 && v.x < cx1 && v.y >= y0 && v.y <= y1) xs.push_back(v.x);
    for (double level : {y0, y1})
      if ((e->a.y - level) * (e->b.y - level) < 0) {
        const double x = e->a.x + (e->b.x - e->a.x) * (level - e->a.y) / (e->b.y - e->a.y);
        if (x > cx0 && x < cx1) xs.push_back(x);
      }
  }
  // Vertical edges split the cell where they pass through it.
  for (const Edge* e : verticals)
    if (std::max(e->a.y, e->b.y) > y0 && std::min(e->a.y, e->b.y) < y1) xs.push_back(e->a.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (size_t s = 0; s + 1 < xs.size(); ++s) {
    const double x0 = xs[s], x1 = xs[s + 1], xm = 0.5 * (x0 + x1);
    if (!(x1 > x0)) continue;
    // The winding number just above the cell's bottom, from the edges at or below it, and the
    // edge pieces inside. Half-open spans [a.x, b.x) count every vertex once.
    int winding = 0;
    cross.clear();
    dirs.clear();
    for (const Edge* e : column) {
      if (!(e->a.x <= xm && xm < e->b.x)) continue;
      const double ym = height(*e, xm);
      if (ym <= y0) {
        winding += e->dir;
      } else if (ym < y1) {
        cross.push_back({std::clamp(height(*e, x0), y0, y1), std::clamp(height(*e, x1), y0, y1)});
        dirs.push_back(e->dir);
      }
    }
    // Order the pieces by height (index sort keeps each piece with its direction).
    std::vector<size_t> order(cross.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return cross[a].y0 + cross[a].y1 < cross[b].y0 + cross[b].y1;
    });
    Level start{y0, y0};
    for (size_t k : order) {
      const int before = winding;
      winding += dirs[k];
      if (before <= 0 && winding > 0) start = cross[k];
      if (before > 0 && winding <= 0) emit_quad(x0, x1, start, cross[k], out);
    }
    if (winding > 0) emit_quad(x0, x1, start, {y1, y1}, out);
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

  std::vector<Edge> edges, vertical;
  for (const TrimLoop& l : loops)
    for (size_t i = 0; i < l.size(); ++i) {
      const Vec2& p = l[i];
      const Vec2& q = l[(i + 1) % l.size()];
      if (p.x == q.x) {
        // Vertical edges cross no slab; they only make slab sides.
        if (p.y != q.y) vertical.push_back({p, q, 0});
        continue;
      }
      edges.push_back(p.x < q.x ? Edge{p, q, +1} : Edge{q, p, -1});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.a.x < b.a.x; });

  std::vector<const Edge*> column, verticals;
  std::vector<double> xs;
  std::vector<Level> cross;
  std::vector<int> dirs;
  for (size_t c = 0; c + 1 < us.size(); ++c) {
    const double cx0 = us[c], cx1 = us[c + 1];
    if (!(cx1 > cx0)) continue;
    column.clear();
    for (const Edge& e : edges) {
      if (e.a.x >= cx1) break;  // sorted by left end
      if (e.b.x > cx0) column.push_back(&e);
    }
    verticals.clear();
    for (const Edge& e : vertical)
      if (e.a.x > cx0 && e.a.x < cx1) verticals.push_back(&e);
    for (size_t r = 0; r + 1 < vs.size(); ++r)
      if (vs[r + 1] > vs[r])
        triangulate_cell(cx0, cx1, vs[r], vs[r + 1], column, verticals, xs, cross, dirs, out);
  }
  return out;
}

}  // namespace strale::curves
