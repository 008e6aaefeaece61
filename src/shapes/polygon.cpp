#include "shapes/polygon.h"

#include <cmath>

namespace strale::shapes {

Polygon::Polygon(const std::vector<Vec3>& points) : Shape(ShapeKind::Polygon) {
  // Split into loops: a loop ends where its first point comes back; an unclosed last loop is
  // closed implicitly.
  std::vector<std::vector<Vec3>> loops;
  size_t i = 0;
  while (i < points.size()) {
    std::vector<Vec3> loop{points[i]};
    size_t j = i + 1;
    for (; j < points.size(); ++j) {
      if (points[j] == points[i]) break;
      loop.push_back(points[j]);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
    i = j + 1;
  }
  // Plane by Newell's method: robust for concave outlines.
  Vec3 n{0, 0, 0};
  Vec3 centroid{0, 0, 0};
  size_t count = 0;
  for (const auto& loop : loops) {
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec3& p = loop[k];
      const Vec3& q = loop[(k + 1) % loop.size()];
      n.x += (p.y - q.y) * (p.z + q.z);
      n.y += (p.z - q.z) * (p.x + q.x);
      n.z += (p.x - q.x) * (p.y + q.y);
      centroid += p;
      ++count;
      bounds_.extend(p);
    }
  }
  if (count == 0 || length(n) == 0) return;  // degenerate: never hit
  normal_ = normalize(n);
  centroid = centroid / double(count);
  distance_ = dot(normal_, centroid);
  int drop = max_axis(math::abs(normal_));
  ax0_ = (drop + 1) % 3;
  ax1_ = (drop + 2) % 3;
  for (const auto& loop : loops)
    for (size_t k = 0; k < loop.size(); ++k)
      edges_.push_back({project(loop[k]), project(loop[(k + 1) % loop.size()])});
}

bool Polygon::inside_2d(const Vec3& p3) const {
  math::Vec2 p = project(p3);
  bool in = false;
  // Half-open crossing rule: an edge counts when it straddles the horizontal line through p
  // with one end strictly above; a point on a shared edge belongs to exactly one side.
  for (const Edge& e : edges_) {
    bool a_above = e.a.y > p.y, b_above = e.b.y > p.y;
    if (a_above == b_above) continue;
    double x = e.a.x + (p.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
    if (p.x < x) in = !in;
  }
  return in;
}

bool Polygon::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  if (edges_.empty()) return false;
  double denom = dot(normal_, ray.direction);
  if (denom == 0) return false;
  double t = (distance_ - dot(normal_, ray.origin)) / denom;
  if (t <= tmin || t >= tmax) return false;
  if (!inside_2d(ray.at(t))) return false;
  hit.t = t;
  hit.normal = normal_;
  hit.shape = this;
  return true;
}

void Polygon::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  Hit h;
  if (intersect(ray, tmin, math::BBox::kInf, h)) out.push_back(h);
}

}  // namespace strale::shapes
