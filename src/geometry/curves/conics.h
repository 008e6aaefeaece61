// Exact conics as rational quadratic NURBS.
#pragma once

#include "geometry/curves/nurbs_curve.h"

namespace strale::curves {

// The notes' circle (Piegl & Tiller): degree 2, 9 control points on the square around the
// circle in the xy plane, knots {0,0,0,1,1,2,2,3,3,4,4,4}, weights 1 at the corners' midpoints
// and 1/sqrt(2) at the corners. Starts at center + (radius, 0, 0), counter-clockwise.
NurbsCurve nurbs_circle(const Vec3& center = {}, double radius = 1);

// An axis-aligned ellipse with semi-axes a (x) and b (y), the circle scaled.
NurbsCurve nurbs_ellipse(const Vec3& center, double a, double b);

// One rational quadratic Bezier arc p0, p1, p2 with middle weight w: an ellipse arc for
// w < 1, a parabola for w = 1, a hyperbola for w > 1.
NurbsCurve conic_arc(const Vec3& p0, const Vec3& p1, const Vec3& p2, double w);

}  // namespace strale::curves
