// Exact operations that change a curve's representation but not its shape.
#pragma once

#include <utility>
#include <vector>

#include "geometry/curves/nurbs_curve.h"

namespace strale::curves {

// Boehm's knot insertion, `times` times at u (inside the domain, end excluded). The total
// multiplicity may reach degree + 1.
NurbsCurve insert_knot(const NurbsCurve& c, double u, int times = 1);

// Inserts every value of `new_knots` (any order, repeats allowed) once.
NurbsCurve refine_knots(const NurbsCurve& c, std::vector<double> new_knots);

// The same curve read backwards: parameter u maps to a + b - u over the domain [a, b].
NurbsCurve reversed(const NurbsCurve& c);

// The same curve on a clamped knot vector over the same domain (end knots of multiplicity
// degree + 1, so the curve starts and ends at its first and last control points).
NurbsCurve clamp_ends(const NurbsCurve& c);

// The same curve at degree + t, with every interior knot's multiplicity raised by t (which
// keeps the continuity). Computed by collocation at the Greville abscissae, which is exact
// because the elevated curve lies in the larger spline space.
NurbsCurve elevate_degree(const NurbsCurve& c, int t = 1);

// Two curves meeting at u (strictly inside the domain): [a, u] and [u, b].
std::pair<NurbsCurve, NurbsCurve> split(const NurbsCurve& c, double u);

// One rational Bezier segment: degree + 1 homogeneous points and its parameter interval.
struct BezierSegment {
  std::vector<Vec4> points;
  double u0 = 0, u1 = 1;
};
std::vector<BezierSegment> to_bezier(const NurbsCurve& c);

}  // namespace strale::curves
