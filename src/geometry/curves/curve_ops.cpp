#include "geometry/curves/curve_ops.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/curves/basis.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"

namespace strale::curves {

namespace {

// One Boehm insertion, u in [knots[p], knots[n]).
void insert_once(NurbsCurve& c, double u) {
  const int p = c.degree, n = c.size();
  const int k = find_span(c.knots, p, n, u);
  const int s = knot_multiplicity(c.knots, u);
  std::vector<Vec4> q(n + 1);
  for (int i = 0; i <= n; ++i) {
    if (i <= k - p) {
      q[i] = c.points[i];
    } else if (i <= k - s) {
      const double alpha = (u - c.knots[i]) / (c.knots[i + p] - c.knots[i]);
      q[i] = c.points[i] * alpha + c.points[i - 1] * (1 - alpha);
    } else {
      q[i] = c.points[i - 1];
    }
  }
  c.points = std::move(q);
  c.knots.insert(c.knots.begin() + k + 1, u);
}

// Solves a dense square system A X = B in place (partial pivoting); B has 4 columns.
void solve(std::vector<double>& a, std::vector<Vec4>& b, int n) {
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r)
      if (std::fabs(a[r * n + col]) > std::fabs(a[piv * n + col])) piv = r;
    if (a[piv * n + col] == 0) throw CurveError("elevate_degree: singular collocation system");
    if (piv != col) {
      for (int j = 0; j < n; ++j) std::swap(a[col * n + j], a[piv * n + j]);
      std::swap(b[col], b[piv]);
    }
    for (int r = col + 1; r < n; ++r) {
      const double f = a[r * n + col] / a[col * n + col];
      if (f == 0) continue;
      for (int j = col; j < n; ++j) a[r * n + j] -= f * a[col * n + j];
      b[r] = b[r] - b[col] * f;
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    Vec4 v = b[r];
    for (int j = r + 1; j < n; ++j) v = v - b[j] * a[r * n + j];
    b[r] = v * (1.0 / a[r * n + r]);
  }
}

}  // namespace

NurbsCurve insert_knot(const NurbsCurve& c, double u, int times) {
  const auto [a, b] = c.domain();
  if (!(u >= a && u < b))
    throw CurveError("insert_knot: u = " + std::to_string(u) + " is outside the domain [" +
                     std::to_string(a) + ", " + std::to_string(b) + ")");
  if (times < 0) throw CurveError("insert_knot: negative count");
  if (knot_multiplicity(c.knots, u) + times > c.degree + 1)
    throw CurveError("insert_knot: multiplicity of " + std::to_string(u) +
                     " would exceed degree + 1");
  NurbsCurve r = c;
  for (int i = 0; i < times; ++i) insert_once(r, u);
  return r;
}

NurbsCurve refine_knots(const NurbsCurve& c, std::vector<double> new_knots) {
  std::sort(new_knots.begin(), new_knots.end());
  NurbsCurve r = c;
  for (double u : new_knots) r = insert_knot(r, u, 1);
  return r;
}

NurbsCurve reversed(const NurbsCurve& c) {
  NurbsCurve r = c;
  const auto [a, b] = c.domain();
  std::reverse(r.points.begin(), r.points.end());
  std::reverse(r.knots.begin(), r.knots.end());
  for (double& k : r.knots) k = a + b - k;
  return r;
}

namespace {

// Raises the multiplicity of the domain start to degree + 1 and drops what lies before it.
NurbsCurve clamp_start(const NurbsCurve& c) {
  const int p = c.degree;
  const double a = c.domain().first;
  const int m = knot_multiplicity(c.knots, a);
  NurbsCurve r = m < p + 1 ? insert_knot(c, a, p + 1 - m) : c;
  // First index of the value a; its p+1 copies start the clamped vector.
  const int j =
      static_cast<int>(std::lower_bound(r.knots.begin(), r.knots.end(), a) - r.knots.begin());
  r.knots.erase(r.knots.begin(), r.knots.begin() + j);
  r.points.erase(r.points.begin(), r.points.begin() + j);
  return r;
}

}  // namespace

NurbsCurve clamp_ends(const NurbsCurve& c) {
  // The end is clamped as the start of the reversed curve.
  return clamp_start(reversed(clamp_start(reversed(clamp_start(c)))));
}

NurbsCurve elevate_degree(const NurbsCurve& c, int t) {
  if (t < 0) throw CurveError("elevate_degree: negative elevation");
  if (t == 0) return c;
  const NurbsCurve cc = clamp_ends(c);
  const int q = cc.degree + t;
  if (q + 1 > kMaxOrder) throw CurveError("elevate_degree: order would exceed the maximum");
  // New knot vector: ends q+1 times, each interior breakpoint (multiplicity m) m+t times.
  const std::vector<double> bp = breakpoints(cc.knots, cc.degree, cc.size());
  std::vector<double> kn(q + 1, bp.front());
  for (size_t i = 1; i + 1 < bp.size(); ++i) {
    const int m = knot_multiplicity(cc.knots, bp[i]);
    for (int j = 0; j < std::min(m + t, q + 1); ++j) kn.push_back(bp[i]);
  }
  for (int i = 0; i <= q; ++i) kn.push_back(bp.back());
  const int n = static_cast<int>(kn.size()) - q - 1;
  // Collocation at the Greville abscissae (Schoenberg-Whitney makes it non-singular).
  std::vector<double> a(static_cast<size_t>(n) * n, 0.0);
  std::vector<Vec4> rhs(n);
  double basis[kMaxOrder];
  for (int i = 0; i < n; ++i) {
    double g = 0;
    for (int j = 1; j <= q; ++j) g += kn[i + j];
    g /= q;
    const int span = find_span(kn, q, n, g);
    basis_functions(kn, span, q, g, basis);
    for (int j = 0; j <= q; ++j) a[static_cast<size_t>(i) * n + span - q + j] = basis[j];
    rhs[i] = cc.point_h(g);
  }
  solve(a, rhs, n);
  NurbsCurve r;
  r.degree = q;
  r.knots = std::move(kn);
  r.points = std::move(rhs);
  return r;
}

std::pair<NurbsCurve, NurbsCurve> split(const NurbsCurve& c, double u) {
  const auto [a, b] = c.domain();
  if (!(u > a && u < b))
    throw CurveError("split: u = " + std::to_string(u) + " must lie strictly inside (" +
                     std::to_string(a) + ", " + std::to_string(b) + ")");
  const int p = c.degree;
  const NurbsCurve r = insert_knot(c, u, p + 1 - knot_multiplicity(c.knots, u));
  const int j =
      static_cast<int>(std::lower_bound(r.knots.begin(), r.knots.end(), u) - r.knots.begin());
  NurbsCurve left, right;
  left.degree = right.degree = p;
  left.knots.assign(r.knots.begin(), r.knots.begin() + j + p + 1);
  left.points.assign(r.points.begin(), r.points.begin() + j);
  right.knots.assign(r.knots.begin() + j, r.knots.end());
  right.points.assign(r.points.begin() + j, r.points.end());
  return {clamp_ends(left), clamp_ends(right)};
}

std::vector<BezierSegment> to_bezier(const NurbsCurve& c) {
  // Bezier point i of span [a, b] is the blossom f(a, ..., a, b, ..., b) with i arguments b:
  // de Boor's triangle on the span's p+1 points, level r using the r-th argument. It needs only
  // the local knots, so unclamped ends need no special care, and nothing is copied.
  const int p = c.degree, n = c.size();
  const std::vector<double>& t = c.knots;
  std::vector<BezierSegment> out;
  Vec4 d[kMaxOrder];
  for (int k = p; k < n; ++k) {
    if (!(t[k] < t[k + 1])) continue;
    BezierSegment s;
    s.u0 = t[k];
    s.u1 = t[k + 1];
    s.points.resize(p + 1);
    for (int i = 0; i <= p; ++i) {
      for (int j = 0; j <= p; ++j) d[j] = c.points[k - p + j];
      for (int r = 1; r <= p; ++r) {
        const double x = r <= p - i ? s.u0 : s.u1;
        for (int j = p; j >= r; --j) {
          const double lo = t[k - p + j], hi = t[k + 1 + j - r];
          const double alpha = (x - lo) / (hi - lo);
          d[j] = d[j - 1] * (1 - alpha) + d[j] * alpha;
        }
      }
      s.points[i] = d[p];
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace strale::curves
