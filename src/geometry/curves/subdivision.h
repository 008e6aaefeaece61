// Subdivision curves: each step adds a point per edge (refinement) and may move the old ones
// (smoothing). Open polylines keep their end points; closed ones wrap around.
#pragma once

#include <span>
#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec3;

// The notes' midpoint method: new point (P_i + P_{i+1}) / 2 on every edge, old interior point
// (P_{i-1} + (M-2) P_i + P_{i+1}) / M. M = 8 is the uniform cubic B-spline's rule (see
// docs/curves.md); M = 6 moves each point onto that spline's limit position instead.
std::vector<Vec3> midpoint_step(std::span<const Vec3> p, double m, bool closed);

// Chaikin's corner cutting: points 1/4 and 3/4 along every edge. Its limit is the uniform
// quadratic B-spline of the polygon.
std::vector<Vec3> chaikin_step(std::span<const Vec3> p, bool closed);

// The interpolating 4-point scheme: old points stay, each edge gets
// (-w) P_{i-1} + (1/2 + w) (P_i + P_{i+1}) - w P_{i+2}; w = 1/16 reproduces cubics.
// Open ends use the reflected ghost points 2 P_0 - P_1 and 2 P_n - P_{n-1}.
std::vector<Vec3> four_point_step(std::span<const Vec3> p, bool closed, double w = 1.0 / 16);

enum class Scheme { Midpoint, Chaikin, FourPoint };

struct SubdivisionOptions {
  Scheme scheme = Scheme::Chaikin;
  int iterations = 4;
  bool closed = false;
  double m = 8;         // midpoint only
  double w = 1.0 / 16;  // four-point only
};

// `iterations` steps; throws CurveError for too few points, bad parameters or a result that
// would exceed 2^24 points.
std::vector<Vec3> subdivide(std::span<const Vec3> p, const SubdivisionOptions& options);

}  // namespace strale::curves
