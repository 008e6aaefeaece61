#include "geometry/curves/bezier.h"

#include "geometry/curves/error.h"

namespace strale::curves {

Vec3 de_casteljau(std::span<const Vec3> points, double t) {
  if (points.empty()) throw CurveError("bezier: no control points");
  std::vector<Vec3> p(points.begin(), points.end());
  for (size_t n = p.size(); n > 1; --n)
    for (size_t i = 0; i + 1 < n; ++i) p[i] = math::lerp(p[i], p[i + 1], t);
  return p[0];
}

std::vector<std::vector<Vec3>> de_casteljau_levels(std::span<const Vec3> points, double t) {
  if (points.empty()) throw CurveError("bezier: no control points");
  std::vector<std::vector<Vec3>> levels{{points.begin(), points.end()}};
  while (levels.back().size() > 1) {
    const auto& prev = levels.back();
    std::vector<Vec3> next(prev.size() - 1);
    for (size_t i = 0; i < next.size(); ++i) next[i] = math::lerp(prev[i], prev[i + 1], t);
    levels.push_back(std::move(next));
  }
  return levels;
}

std::pair<std::vector<Vec3>, std::vector<Vec3>> bezier_subdivide(std::span<const Vec3> points,
                                                                 double t) {
  const auto levels = de_casteljau_levels(points, t);
  std::vector<Vec3> left, right;
  for (const auto& l : levels) left.push_back(l.front());
  for (auto it = levels.rbegin(); it != levels.rend(); ++it) right.push_back(it->back());
  return {left, right};
}

}  // namespace strale::curves
