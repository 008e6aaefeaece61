// Real roots of polynomials of small degree (at most kMaxSmallDegree) in an interval, without
// heap allocation: the interval is cut at the derivative's roots (recursively), so that the
// polynomial is monotonic on each piece, and each piece with a sign change is solved by Newton
// steps kept inside a shrinking bracket. The shapes call it once per segment per ray.
#pragma once

#include <algorithm>
#include <cmath>

namespace strale::shapes {

inline constexpr int kMaxSmallDegree = 6;

namespace detail {

inline double horner(const double* a, int n, double t) {  // a[0] + ... + a[n] t^n
  double v = a[n];
  for (int k = n - 1; k >= 0; --k) v = v * t + a[k];
  return v;
}

// The root in (lo, hi) of a monotonic piece where f(lo) and f(hi) differ in sign.
inline double bracketed_root(const double* a, const double* d, int n, double lo, double hi,
                             double flo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    double fx = horner(a, n, x);
    if (fx == 0) return x;
    if ((fx < 0) == (flo < 0))
      lo = x, flo = fx;
    else
      hi = x;
    double dfx = horner(d, n - 1, x);
    double next = dfx != 0 ? x - fx / dfx : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - x) <= 1e-15 * std::max(1.0, std::fabs(x)) || !(hi > lo)) return next;
    x = next;
  }
  return x;
}

// Roots of a[0..n] in (lo, hi), ascending, into out; returns their count.
inline int roots_in(const double* a, int n, double lo, double hi, double* out) {
  if (n < 1 || !(lo < hi)) return 0;
  if (n == 1) {
    double t = -a[0] / a[1];
    if (t > lo && t < hi) {
      out[0] = t;
      return 1;
    }
    return 0;
  }
  double d[kMaxSmallDegree] = {};
  for (int k = 1; k <= n; ++k) d[k - 1] = a[k] * k;
  double cuts[kMaxSmallDegree + 2] = {};
  int nc = 1 + roots_in(d, n - 1, lo, hi, cuts + 1);
  cuts[0] = lo;
  cuts[nc++] = hi;
  int count = 0;
  double fa = horner(a, n, cuts[0]);
  for (int k = 0; k + 1 < nc; ++k) {
    double fb = horner(a, n, cuts[k + 1]);
    if (fa == 0 && k > 0) {
      out[count++] = cuts[k];  // a root exactly at a cut
    } else if ((fa < 0) != (fb < 0) && fb != 0) {
      out[count++] = bracketed_root(a, d, n, cuts[k], cuts[k + 1], fa);
    }
    fa = fb;
  }
  return count;
}

}  // namespace detail

// The real roots of c[0] + c[1] t + ... + c[n] t^n (n <= kMaxSmallDegree) in (lo, hi),
// ascending; leading coefficients negligible beside the largest one are dropped first.
inline int small_real_roots(const double* c, int n, double lo, double hi, double* out) {
  double big = 0;
  for (int k = 0; k <= n; ++k) big = std::max(big, std::fabs(c[k]));
  while (n >= 0 && !(std::fabs(c[n]) > big * 1e-12)) --n;
  if (n < 1) return 0;
  return detail::roots_in(c, n, lo, hi, out);
}

}  // namespace strale::shapes
