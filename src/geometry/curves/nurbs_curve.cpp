#include "geometry/curves/nurbs_curve.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/curves/basis.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"

namespace strale::curves {

namespace {

void check_weight(double w, size_t i) {
  if (!std::isfinite(w)) throw CurveError("weight " + std::to_string(i) + " is not finite");
  if (w <= 0)
    throw CurveError("weight " + std::to_string(i) + " is " + std::to_string(w) +
                     " (weights must be > 0)");
}

void check_point(const Vec4& p, size_t i) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw CurveError("control point " + std::to_string(i) + " is not finite");
  check_weight(p.w, i);
}

double binomial(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

NurbsCurve NurbsCurve::make(int degree, std::vector<double> knots, std::span<const Vec3> points,
                            std::span<const double> weights) {
  if (!weights.empty() && weights.size() != points.size())
    throw CurveError("weight count " + std::to_string(weights.size()) + " != point count " +
                     std::to_string(points.size()));
  std::vector<Vec4> h(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    check_weight(w, i);
    h[i] = {points[i].x * w, points[i].y * w, points[i].z * w, w};
  }
  return make_homogeneous(degree, std::move(knots), std::move(h));
}

NurbsCurve NurbsCurve::make_homogeneous(int degree, std::vector<double> knots,
                                        std::vector<Vec4> points) {
  NurbsCurve c;
  c.degree = degree;
  c.knots = std::move(knots);
  c.points = std::move(points);
  c.validate();
  return c;
}

void NurbsCurve::validate() const {
  if (degree < 0) throw CurveError("degree " + std::to_string(degree) + " < 0 (order < 1)");
  validate_knots(knots, static_cast<int>(points.size()), degree + 1);
  for (size_t i = 0; i < points.size(); ++i) check_point(points[i], i);
}

bool NurbsCurve::rational() const {
  return std::any_of(points.begin(), points.end(), [](const Vec4& p) { return p.w != 1.0; });
}

namespace {

// The triangular scheme with the degree known at compile time, so the loops unroll.
template <int P>
Vec4 point_fixed(const NurbsCurve& c, int span, double u) {
  const double* k = c.knots.data();
  double n[P + 1], left[P + 1], right[P + 1];
  n[0] = 1;
  for (int j = 1; j <= P; ++j) {
    left[j] = u - k[span + 1 - j];
    right[j] = k[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double t = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    n[j] = saved;
  }
  const Vec4* p = c.points.data() + span - P;
  Vec4 r = p[0] * n[0];
  for (int j = 1; j <= P; ++j) r += p[j] * n[j];
  return r;
}

}  // namespace

Vec4 NurbsCurve::point_h(double u) const {
  const double a = knots[degree], b = knots[points.size()];
  u = u < a ? a : (u > b ? b : u);
  const int span = find_span(knots, degree, size(), u);
  switch (degree) {
    case 1:
      return point_fixed<1>(*this, span, u);
    case 2:
      return point_fixed<2>(*this, span, u);
    case 3:
      return point_fixed<3>(*this, span, u);
    default:
      break;
  }
  double n[kMaxOrder];
  basis_functions(knots, span, degree, u, n);
  Vec4 r;
  for (int j = 0; j <= degree; ++j) r += points[span - degree + j] * n[j];
  return r;
}

Vec3 NurbsCurve::point(double u) const {
  const Vec4 h = point_h(u);
  const double iw = 1.0 / h.w;
  return {h.x * iw, h.y * iw, h.z * iw};
}

void NurbsCurve::derivatives(double u, int n, Vec3* out) const {
  const auto [a, b] = domain();
  u = std::clamp(u, a, b);
  const int span = find_span(knots, degree, size(), u);
  const int w = degree + 1;
  std::vector<double> d((n + 1) * w);
  basis_derivatives(knots, span, degree, u, n, d.data());
  // Derivatives of the homogeneous curve A(u) (xyz part) and of its weight w(u).
  std::vector<Vec3> ad(n + 1);
  std::vector<double> wd(n + 1, 0.0);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= degree; ++j) {
      const Vec4& p = points[span - degree + j];
      ad[k] += p.xyz() * d[k * w + j];
      wd[k] += p.w * d[k * w + j];
    }
  // C = A / w, so C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w.
  for (int k = 0; k <= n; ++k) {
    Vec3 v = ad[k];
    for (int i = 1; i <= k; ++i) v -= out[k - i] * (binomial(k, i) * wd[i]);
    out[k] = v / wd[0];
  }
}

Vec3 NurbsCurve::tangent(double u) const {
  Vec3 d[2];
  derivatives(u, 1, d);
  return d[1];
}

Vec4 de_boor(const NurbsCurve& c, double u) {
  const auto [a, b] = c.domain();
  u = std::clamp(u, a, b);
  const int p = c.degree;
  const int k = find_span(c.knots, p, c.size(), u);
  Vec4 d[kMaxOrder];
  for (int j = 0; j <= p; ++j) d[j] = c.points[k - p + j];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double lo = c.knots[k - p + j], hi = c.knots[k + 1 + j - r];
      const double alpha = (u - lo) / (hi - lo);
      d[j] = d[j - 1] * (1 - alpha) + d[j] * alpha;
    }
  return d[p];
}

CurveSampler::CurveSampler(const NurbsCurve& curve) : order_(curve.order()) {
  const int p = curve.degree;
  const int n = curve.size();
  // Per non-empty span, evaluate the homogeneous curve's derivatives at the span start:
  // the Taylor coefficients A^(k)(u0)/k! are the power-basis coefficients in (u - u0).
  std::vector<double> d((p + 1) * (p + 1));
  for (int s = p; s < n; ++s) {
    if (curve.knots[s] == curve.knots[s + 1]) continue;
    const double u0 = curve.knots[s];
    basis_derivatives(curve.knots, s, p, u0, p, d.data());
    const double len = curve.knots[s + 1] - u0;
    breaks_.push_back(u0);
    inv_len_.push_back(1.0 / len);
    // Scaled to the local parameter t = (u - u0) / len in [0, 1], which keeps Horner stable.
    double scale = 1;
    for (int k = 0; k <= p; ++k) {
      if (k > 0) scale *= len / k;
      Vec4 c;
      for (int j = 0; j <= p; ++j) c += curve.points[s - p + j] * d[k * (p + 1) + j];
      coef_.push_back(c.x * scale);
      coef_.push_back(c.y * scale);
      coef_.push_back(c.z * scale);
      coef_.push_back(c.w * scale);
    }
  }
  breaks_.push_back(curve.domain().second);
}

Vec3 CurveSampler::eval_span(int s, double u) const {
  const double t = (u - breaks_[s]) * inv_len_[s];
  const double* c = coef_.data() + static_cast<size_t>(s) * order_ * 4;
  double x = 0, y = 0, z = 0, w = 0;
  for (int k = order_ - 1; k >= 0; --k) {
    x = x * t + c[4 * k];
    y = y * t + c[4 * k + 1];
    z = z * t + c[4 * k + 2];
    w = w * t + c[4 * k + 3];
  }
  const double iw = 1.0 / w;
  return {x * iw, y * iw, z * iw};
}

Vec3 CurveSampler::point(double u) const {
  const int spans = static_cast<int>(breaks_.size()) - 1;
  u = std::clamp(u, breaks_.front(), breaks_.back());
  auto it = std::upper_bound(breaks_.begin(), breaks_.end() - 1, u);
  const int s = std::max(0, static_cast<int>(it - breaks_.begin()) - 1);
  return eval_span(std::min(s, spans - 1), u);
}

void CurveSampler::sample_uniform(int n, Vec3* out) const {
  const double a = breaks_.front(), b = breaks_.back();
  const int last = static_cast<int>(breaks_.size()) - 2;
  const double step = (b - a) / (n - 1);
  int s = 0;
  for (int i = 0; i < n; ++i) {
    const double u = i == n - 1 ? b : a + step * i;
    while (s < last && u >= breaks_[s + 1]) ++s;
    out[i] = eval_span(s, u);
  }
}

void CurveSampler::sample_sorted(std::span<const double> us, Vec3* out) const {
  const int last = static_cast<int>(breaks_.size()) - 2;
  int s = 0;
  for (size_t i = 0; i < us.size(); ++i) {
    const double u = std::clamp(us[i], breaks_.front(), breaks_.back());
    while (s < last && u >= breaks_[s + 1]) ++s;
    out[i] = eval_span(s, u);
  }
}

}  // namespace strale::curves
