// Knot vectors: construction, validation and span search.
#pragma once

#include <span>
#include <vector>

namespace strale::curves {

// Uniform (periodic-style) knots t_i = start + i * step for n_points control points.
std::vector<double> uniform_knots(int n_points, int degree, double start = 0, double step = 1);

// Clamped (open) uniform knots: degree+1 equal knots at both ends, integer spacing between,
// so the curve interpolates its first and last control points. Domain [0, n_points - degree].
std::vector<double> clamped_knots(int n_points, int degree);

// Throws CurveError naming the offending index unless: order >= 1, order <= kMaxOrder,
// n_points >= order, knots.size() == n_points + order, every knot finite, non-decreasing,
// no interior knot of multiplicity > order (which would break the curve apart) and a non-empty
// domain [knots[order-1], knots[n_points]]. `what` prefixes the message ("u knots", ...).
void validate_knots(std::span<const double> knots, int n_points, int order,
                    const char* what = "knots");

// Index i of the knot span with knots[i] <= u < knots[i+1], clamped to the curve's domain
// [degree, n_points - 1]; u at the domain end belongs to the last non-empty span.
int find_span(std::span<const double> knots, int degree, int n_points, double u);

// Number of knots equal to u.
int knot_multiplicity(std::span<const double> knots, double u);

// The distinct knot values inside the domain, ends included (the Bezier breakpoints).
std::vector<double> breakpoints(std::span<const double> knots, int degree, int n_points);

}  // namespace strale::curves
