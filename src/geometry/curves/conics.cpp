#include "geometry/curves/conics.h"

#include <cmath>

#include "geometry/curves/error.h"

namespace strale::curves {

NurbsCurve nurbs_ellipse(const Vec3& center, double a, double b) {
  if (!(a > 0) || !(b > 0)) throw CurveError("ellipse: semi-axes must be > 0");
  const double corner[9][2] = {{1, 0},   {1, 1},  {0, 1},  {-1, 1}, {-1, 0},
                               {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  const double w = std::sqrt(0.5);
  Vec3 pts[9];
  double weights[9];
  for (int i = 0; i < 9; ++i) {
    pts[i] = center + Vec3(corner[i][0] * a, corner[i][1] * b, 0);
    weights[i] = i % 2 ? w : 1.0;
  }
  return NurbsCurve::make(2, {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, pts, weights);
}

NurbsCurve nurbs_circle(const Vec3& center, double radius) {
  if (!(radius > 0)) throw CurveError("circle: radius must be > 0");
  return nurbs_ellipse(center, radius, radius);
}

NurbsCurve conic_arc(const Vec3& p0, const Vec3& p1, const Vec3& p2, double w) {
  const Vec3 pts[3] = {p0, p1, p2};
  const double weights[3] = {1, w, 1};
  return NurbsCurve::make(2, {0, 0, 0, 1, 1, 1}, pts, weights);
}

}  // namespace strale::curves
