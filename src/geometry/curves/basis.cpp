#include "geometry/curves/basis.h"

#include "geometry/curves/error.h"

namespace strale::curves {

double cox_de_boor(std::span<const double> knots, int i, int p, double u) {
  const int m = static_cast<int>(knots.size()) - 1;
  if (p == 0) {
    if (knots[i] <= u && u < knots[i + 1]) return 1;
    // Close the last non-empty interval at the right end of the knot vector.
    if (u == knots[m] && knots[i + 1] == knots[m] && knots[i] < knots[i + 1]) return 1;
    return 0;
  }
  double a = 0, b = 0;
  const double da = knots[i + p] - knots[i];
  const double db = knots[i + p + 1] - knots[i + 1];
  if (da != 0) a = (u - knots[i]) / da * cox_de_boor(knots, i, p - 1, u);
  if (db != 0) b = (knots[i + p + 1] - u) / db * cox_de_boor(knots, i + 1, p - 1, u);
  return a + b;
}

void basis_functions(std::span<const double> knots, int span, int p, double u, double* out) {
  // left[j] = u - u_{span+1-j}, right[j] = u_{span+j} - u: the distances the recursion needs.
  double left[kMaxOrder], right[kMaxOrder];
  out[0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      // On a non-empty span these denominators are positive, so no guard is needed.
      const double t = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    out[j] = saved;
  }
}

void basis_derivatives(std::span<const double> knots, int span, int p, double u, int n,
                       double* ders) {
  const int w = p + 1;
  // tri[d][r] = N_{span-d+r, d}(u) for every degree d <= p: the lower-degree functions that
  // the derivative formula combines.
  double tri[kMaxOrder][kMaxOrder];
  double left[kMaxOrder], right[kMaxOrder];
  tri[0][0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double t = tri[j - 1][r] / (right[r + 1] + left[j - r]);
      tri[j][r] = saved + right[r + 1] * t;
      saved = left[j - r] * t;
    }
    tri[j][j] = saved;
  }
  for (int r = 0; r <= p; ++r) ders[r] = tri[p][r];
  for (int k = 1; k <= n; ++k)
    for (int r = 0; r <= p; ++r) ders[k * w + r] = 0;
  const int kmax = n < p ? n : p;
  // d^k N_{i,p} = p!/(p-k)! * sum_j a_{k,j} N_{i+j, p-k}, with a_{0,0} = 1 and
  // a_{k,j} = (a_{k-1,j} - a_{k-1,j-1}) / (u_{i+p+j-k+1} - u_{i+j}); terms with a zero-length
  // denominator vanish (0/0 := 0).
  for (int r = 0; r <= p; ++r) {
    const int i = span - p + r;
    double a_prev[kMaxOrder], a_cur[kMaxOrder];
    a_prev[0] = 1;
    double factor = 1;
    for (int k = 1; k <= kmax; ++k) {
      factor *= p - k + 1;
      for (int j = 0; j <= k; ++j) {
        const double up = j < k ? a_prev[j] : 0;
        const double down = j > 0 ? a_prev[j - 1] : 0;
        const double denom = knots[i + p + j - k + 1] - knots[i + j];
        a_cur[j] = denom != 0 ? (up - down) / denom : 0;
      }
      // Combine with N_{i+j, p-k}, which is tri[p-k][r-k+j] when its index lies in the span's
      // triangle (and zero otherwise).
      double sum = 0;
      for (int j = 0; j <= k; ++j) {
        const int idx = r - k + j;
        if (idx >= 0 && idx <= p - k) sum += a_cur[j] * tri[p - k][idx];
      }
      ders[k * w + r] = factor * sum;
      for (int j = 0; j <= k; ++j) a_prev[j] = a_cur[j];
    }
  }
}

void basis_first_derivatives(std::span<const double> knots, int span, int p, double u, double* out,
                             double* d) {
  if (p == 0) {
    out[0] = 1;
    d[0] = 0;
    return;
  }
  // Degree p - 1 first: lower[r] = N_{span-p+1+r, p-1}(u), r = 0..p-1.
  double lower[kMaxOrder];
  basis_functions(knots, span, p - 1, u, lower);
  for (int r = 0; r <= p; ++r) {
    const int i = span - p + r;
    // N_{i,p-1} is lower[r-1], N_{i+1,p-1} is lower[r] (when inside the span's triangle).
    const double a = r > 0 ? lower[r - 1] / (knots[i + p] - knots[i]) : 0;
    const double b = r < p ? lower[r] / (knots[i + p + 1] - knots[i + 1]) : 0;
    d[r] = p * (a - b);
  }
  // Degree p from the same lower row: N_{i,p} = w_i N_{i,p-1} + (1 - w_{i+1}) N_{i+1,p-1}.
  for (int r = 0; r <= p; ++r) {
    const int i = span - p + r;
    const double a = r > 0 ? (u - knots[i]) / (knots[i + p] - knots[i]) * lower[r - 1] : 0;
    const double b =
        r < p ? (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1]) * lower[r] : 0;
    out[r] = a + b;
  }
}

}  // namespace strale::curves
