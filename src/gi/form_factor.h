// Analytic form factors: from a differential area to a polygon by Lambert's contour integral, and
// from polygon to polygon by integrating that over the source. Neither sees occluders.
#pragma once

#include "gi/polygon.h"

namespace strale::gi {

// F from the differential area at x with unit normal n to the polygon: the fraction of the
// energy leaving dA (diffusely) that reaches the polygon. Lambert: F = (1/2pi) |sum_k gamma_k
// (n . (R_k x R_k+1) / |R_k x R_k+1|)| over the edges, R_k = corner k - x, gamma_k the angle the
// edge subtends. The part of the polygon behind dA's plane is cut off first, so the formula
// holds for any placement.
double point_to_polygon(const Vec3& x, const Vec3& n, const Poly& target);

// F from `source` (facing along its right-hand normal) to `target`: (1/A) of the integral of
// point_to_polygon over the source. The source's fan triangles are cut into 4^levels pieces, each
// integrated with Radon's 7-point rule; the integrand has a logarithmic edge where the polygons
// touch, so adjacent polygons need a few levels.
double polygon_to_polygon(const Poly& source, const Poly& target, int levels = 0);

}  // namespace strale::gi
