// Tensor-product NURBS surfaces with normals.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec3;
using math::Vec4;

struct SurfacePoint {
  Vec3 position;
  Vec3 du, dv;  // first partial derivatives
  Vec3 normal;  // unit du x dv (a nearby non-degenerate normal at poles)
};

// Control net of count_u x count_v homogeneous points, row i along u: points[i * count_v + j].
struct NurbsSurface {
  int degree_u = 0, degree_v = 0;
  int count_u = 0, count_v = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<Vec4> points;

  // Validates (CurveError): knots per direction, point count, weights > 0, finite values.
  static NurbsSurface make(int degree_u, int degree_v, std::vector<double> knots_u,
                           std::vector<double> knots_v, int count_u, int count_v,
                           std::span<const Vec3> points, std::span<const double> weights = {});
  void validate() const;

  const Vec4& at(int i, int j) const { return points[static_cast<size_t>(i) * count_v + j]; }
  std::pair<double, double> domain_u() const { return {knots_u[degree_u], knots_u[count_u]}; }
  std::pair<double, double> domain_v() const { return {knots_v[degree_v], knots_v[count_v]}; }

  Vec4 point_h(double u, double v) const;
  Vec3 point(double u, double v) const { return point_h(u, v).project(); }
  SurfacePoint evaluate(double u, double v) const;  // position, partials, normal
};

}  // namespace strale::curves
