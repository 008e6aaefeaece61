// Surfaces shared by the surface and oracle tests.
#pragma once

#include <cmath>
#include <vector>

#include "geometry/curves/knots.h"
#include "geometry/curves/nurbs_surface.h"

namespace strale::curves::testing {

// Greville abscissae of a knot vector: the control point "positions" that make x(u) = u.
inline std::vector<double> greville(const std::vector<double>& k, int p) {
  std::vector<double> g(k.size() - p - 1);
  for (size_t i = 0; i < g.size(); ++i) {
    double s = 0;
    for (int j = 1; j <= p; ++j) s += k[i + j];
    g[i] = s / p;
  }
  return g;
}

// A bicubic height field over [0,2] x [0,3] with x = u and y = v exactly, so any emitted vertex
// (x, y, z) can be checked against z(x, y).
inline NurbsSurface height_field() {
  const std::vector<double> ku = {0, 0, 0, 0, 1, 2, 2, 2, 2};
  const std::vector<double> kv = {0, 0, 0, 0, 1, 1.5, 3, 3, 3, 3};
  const auto gu = greville(ku, 3), gv = greville(kv, 3);
  std::vector<math::Vec3> pts;
  for (size_t i = 0; i < gu.size(); ++i)
    for (size_t j = 0; j < gv.size(); ++j)
      pts.push_back({gu[i], gv[j], std::sin(1.3 * i + 0.7 * j) * (1 + 0.2 * i)});
  return NurbsSurface::make(3, 3, ku, kv, static_cast<int>(gu.size()), static_cast<int>(gv.size()),
                            pts);
}

// A quarter cylinder of radius 2 and height 3 around the z axis: rational quadratic in u.
inline NurbsSurface quarter_cylinder() {
  const double w = std::sqrt(0.5);
  const std::vector<math::Vec3> pts = {{2, 0, 0}, {2, 0, 3}, {2, 2, 0},
                                       {2, 2, 3}, {0, 2, 0}, {0, 2, 3}};
  const std::vector<double> weights = {1, 1, w, w, 1, 1};
  return NurbsSurface::make(2, 1, {0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, 3, 2, pts, weights);
}

// The unit sphere, rational in both directions: the notes' circle (u, around z) times a
// rational semicircle from the south to the north pole (v). Rows at the poles collapse.
inline NurbsSurface unit_sphere() {
  const double w = std::sqrt(0.5);
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double r[5] = {0, 1, 1, 1, 0}, z[5] = {-1, -1, 0, 1, 1};
  std::vector<math::Vec3> pts;
  std::vector<double> weights;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 5; ++j) {
      pts.push_back({cx[i] * r[j], cy[i] * r[j], z[j]});
      weights.push_back((i % 2 ? w : 1.0) * (j % 2 ? w : 1.0));
    }
  return NurbsSurface::make(2, 2, {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, {0, 0, 0, 1, 1, 2, 2, 2}, 9,
                            5, pts, weights);
}

}  // namespace strale::curves::testing
