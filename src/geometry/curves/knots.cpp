#include "geometry/curves/knots.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/curves/error.h"

namespace strale::curves {

std::vector<double> uniform_knots(int n_points, int degree, double start, double step) {
  if (n_points < 1 || degree < 0)
    throw CurveError("uniform_knots: need n_points >= 1, degree >= 0");
  std::vector<double> k(n_points + degree + 1);
  for (size_t i = 0; i < k.size(); ++i) k[i] = start + step * static_cast<double>(i);
  return k;
}

std::vector<double> clamped_knots(int n_points, int degree) {
  if (degree < 0 || n_points < degree + 1) {
    std::ostringstream m;
    m << "clamped_knots: " << n_points << " points are too few for degree " << degree
      << " (need at least " << degree + 1 << ")";
    throw CurveError(m.str());
  }
  std::vector<double> k;
  k.reserve(n_points + degree + 1);
  const int segments = n_points - degree;
  for (int i = 0; i <= degree; ++i) k.push_back(0);
  for (int i = 1; i < segments; ++i) k.push_back(i);
  for (int i = 0; i <= degree; ++i) k.push_back(segments);
  return k;
}

void validate_knots(std::span<const double> knots, int n_points, int order, const char* what) {
  auto fail = [&](const std::string& msg) { throw CurveError(std::string(what) + ": " + msg); };
  if (order < 1) fail("order " + std::to_string(order) + " < 1 (order = degree + 1)");
  if (order > kMaxOrder)
    fail("order " + std::to_string(order) + " exceeds the maximum " + std::to_string(kMaxOrder));
  if (n_points < order)
    fail("too few control points: " + std::to_string(n_points) + " for order " +
         std::to_string(order) + " (need at least the order)");
  if (knots.size() != static_cast<size_t>(n_points + order))
    fail("knot count " + std::to_string(knots.size()) +
         " != points + order = " + std::to_string(n_points) + " + " + std::to_string(order));
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail("knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1]) {
      std::ostringstream m;
      m.precision(17);
      m << "knots not non-decreasing at index " << i << " (" << knots[i - 1] << " then " << knots[i]
        << ")";
      fail(m.str());
    }
  }
  // Interior multiplicity above the order would leave a gap where no basis function lives.
  for (size_t i = 0; i + order < knots.size(); ++i)
    if (knots[i] == knots[i + order] && i > 0 && i + order + 1 < knots.size())
      fail("knot " + std::to_string(i) + " has multiplicity above the order " +
           std::to_string(order));
  if (!(knots[order - 1] < knots[n_points]))
    fail("empty parameter domain [knot " + std::to_string(order - 1) + ", knot " +
         std::to_string(n_points) + "]");
}

int find_span(std::span<const double> knots, int degree, int n_points, double u) {
  const int lo = degree, hi = n_points - 1;
  if (u >= knots[hi + 1]) {
    // At (or past) the domain end: the last span of positive length.
    int s = hi;
    while (s > lo && knots[s] == knots[s + 1]) --s;
    return s;
  }
  if (u <= knots[lo]) {
    int s = lo;
    while (s < hi && knots[s + 1] <= u) ++s;
    return s;
  }
  // upper_bound finds the first knot > u; the span starts one before it.
  auto it = std::upper_bound(knots.begin() + lo, knots.begin() + hi + 1, u);
  return static_cast<int>(it - knots.begin()) - 1;
}

int knot_multiplicity(std::span<const double> knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

std::vector<double> breakpoints(std::span<const double> knots, int degree, int n_points) {
  std::vector<double> b;
  for (int i = degree; i <= n_points; ++i)
    if (b.empty() || knots[i] != b.back()) b.push_back(knots[i]);
  return b;
}

}  // namespace strale::curves
