#include "gi/form_factor.h"

#include <cmath>
#include <numbers>

namespace strale::gi {

double point_to_polygon(const Vec3& x, const Vec3& n, const Poly& target) {
  const Poly visible = clip_above(target, x, n);
  double sum = 0;
  for (int k = 0; k < visible.n; ++k) {
    const Vec3 a = visible[k] - x, b = visible[(k + 1) % visible.n] - x;
    const Vec3 c = cross(a, b);
    const double cl = length(c);
    if (cl <= 1e-300) continue;  // the edge points at x: it subtends no angle
    const double gamma = std::atan2(cl, dot(a, b));
    sum += gamma * dot(n, c) / cl;
  }
  return std::fabs(sum) / (2 * std::numbers::pi);
}

namespace {

double integrate_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n,
                          const Poly& target, int levels) {
  if (levels > 0) {
    const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
    return integrate_triangle(a, ab, ca, n, target, levels - 1) +
           integrate_triangle(ab, b, bc, n, target, levels - 1) +
           integrate_triangle(ca, bc, c, n, target, levels - 1) +
           integrate_triangle(ab, bc, ca, n, target, levels - 1);
  }
  std::array<QuadraturePoint, 7 * Poly::kMax> q;
  const int count = quadrature(Poly{a, b, c}, true, q);
  double sum = 0;
  for (int i = 0; i < count; ++i) sum += q[i].w * point_to_polygon(q[i].x, n, target);
  return sum;
}

}  // namespace

double polygon_to_polygon(const Poly& source, const Poly& target, int levels) {
  const double a = area(source);
  if (a <= 0) return 0;
  const Vec3 n = unit_normal(source);
  double sum = 0;
  for (int i = 1; i + 1 < source.n; ++i)
    sum += integrate_triangle(source[0], source[i], source[i + 1], n, target, levels);
  return sum / a;
}

}  // namespace strale::gi
