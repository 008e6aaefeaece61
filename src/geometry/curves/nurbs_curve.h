// NURBS curves of any degree: rational B-splines over homogeneous control points.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec3;
using math::Vec4;

// A B-spline curve over homogeneous points (w*x, w*y, w*z, w). A plain (non-rational)
// B-spline is the special case w = 1 everywhere.
struct NurbsCurve {
  int degree = 0;
  std::vector<double> knots;  // points.size() + degree + 1 values
  std::vector<Vec4> points;   // homogeneous control points

  // Builds and validates: Cartesian points and optional weights (empty = all 1).
  // Throws CurveError on bad knots, weights <= 0, NaN/inf or too few points.
  static NurbsCurve make(int degree, std::vector<double> knots, std::span<const Vec3> points,
                         std::span<const double> weights = {});
  // From homogeneous points, validated the same way.
  static NurbsCurve make_homogeneous(int degree, std::vector<double> knots,
                                     std::vector<Vec4> points);

  void validate() const;  // throws CurveError
  int order() const { return degree + 1; }
  int size() const { return static_cast<int>(points.size()); }
  std::pair<double, double> domain() const { return {knots[degree], knots[points.size()]}; }
  bool rational() const;
  Vec3 control_point(int i) const { return points[i].project(); }
  double weight(int i) const { return points[i].w; }

  Vec4 point_h(double u) const;  // homogeneous point at u (u clamped into the domain)
  Vec3 point(double u) const;
  // out[0..n]: the point and its first n derivatives (rational quotient rule).
  void derivatives(double u, int n, Vec3* out) const;
  Vec3 tangent(double u) const;  // first derivative
};

// de Boor's algorithm, the B-spline counterpart of de Casteljau's construction: repeated
// linear interpolation of the span's p+1 homogeneous points. Same result as point_h.
Vec4 de_boor(const NurbsCurve& c, double u);

// Samples a curve fast at many parameters: each knot span is turned once into power-basis
// polynomials of the homogeneous coordinates, so a point costs one Horner pass and a division.
class CurveSampler {
 public:
  explicit CurveSampler(const NurbsCurve& curve);
  Vec3 point(double u) const;
  // n >= 2 points at evenly spaced parameters over the whole domain, ends included.
  void sample_uniform(int n, Vec3* out) const;
  // Points at ascending parameters; walks the spans instead of searching them.
  void sample_sorted(std::span<const double> us, Vec3* out) const;

 private:
  int order_ = 0;
  std::vector<double> breaks_;   // span starts, plus the domain end
  std::vector<double> inv_len_;  // 1 / span length
  std::vector<double> coef_;     // per span: order_ * 4 coefficients, lowest power first
  Vec3 eval_span(int s, double u) const;
};

}  // namespace strale::curves
