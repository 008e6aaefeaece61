// Small convex planar polygons: the shape of every patch and element, and what the form-factor
// code clips and integrates. A fixed buffer, as clipping a patch against a plane adds at most one
// corner and elements never have more than a few.
#pragma once

#include <array>

#include "math/vec.h"

namespace strale::gi {

using math::Vec3;

struct Poly {
  static constexpr int kMax = 16;
  std::array<Vec3, kMax> p;
  int n = 0;

  Poly() = default;
  Poly(std::initializer_list<Vec3> points);
  void push(const Vec3& v) {
    if (n < kMax) p[n++] = v;
  }
  const Vec3& operator[](int i) const { return p[i]; }
};

// Twice the vector area (Newell's method): its length is 2 * area, its direction the normal by
// the right-hand rule over the corners' order.
Vec3 vector_area2(const Poly& poly);
double area(const Poly& poly);
Vec3 unit_normal(const Poly& poly);
Vec3 centroid(const Poly& poly);  // of the area, not of the corners

// The part of the polygon where dot(n, x - origin) >= 0 (Sutherland-Hodgman against one plane).
Poly clip_above(const Poly& poly, const Vec3& origin, const Vec3& n);

// The corners in reverse order: the other side of a thin surface.
Poly reversed(const Poly& poly);

// Quadrature points with weights summing to the area: a fan of triangles from corner 0, each
// with the order-2 (3 points) or, for `dense`, 7-point rule. Exact for polynomials of degree 2
// (5 dense) over the polygon.
struct QuadraturePoint {
  Vec3 x;
  double w;
};
int quadrature(const Poly& poly, bool dense, std::array<QuadraturePoint, 7 * Poly::kMax>& out);

}  // namespace strale::gi
