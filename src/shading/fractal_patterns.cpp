#include "shading/fractal_patterns.h"

#include <cmath>
#include <complex>

namespace strale::shading {

namespace {

using Complex = std::complex<double>;
using scene::PatternKind;

// Values outside [0, 1] wrap as POV-Ray's fractals do: modulo 1.00001, then up by 1 when
// negative (measured on the real axis: 8.75 gives 0.74992, 9.99 gives 0.98991, -6.25 gives
// 0.75006).
double wrap(double v) {
  if (v >= 0 && v <= 1) return v;
  if (!std::isfinite(v)) return 0;
  double r = std::fmod(v, 1.00001);
  return r < 0 ? r + 1 : r;
}

// z^n for the integer exponents of mandel and julia (2 to 33), by repeated products as the
// value of a polynomial.
Complex power(Complex z, int n) {
  Complex r = z;
  for (int i = 1; i < n; ++i) r *= z;
  return r;
}

// What the exterior or interior type makes of the orbit (measured): 0 the factor, 1 (exterior)
// the share of iterations done before the escape, (interior) the least |z| of the orbit; 2 and
// 3 the real and imaginary parts of the last z, 4 and 5 their squares, all times the factor;
// 6 factor |z| outside, but re^2 + factor im^2 inside (measured: factors 0.5 to 4 at a fixed
// point z = 0.0528 + 0.2236i give 0.00279 + 0.05 factor).
double orbit_value(int type, double factor, Complex z, double done, double min_abs, bool inside) {
  switch (type) {
    case 1:
      return inside ? factor * min_abs : done;
    case 2:
      return factor * z.real();
    case 3:
      return factor * z.imag();
    case 4:
      return factor * z.real() * z.real();
    case 5:
      return factor * z.imag() * z.imag();
    case 6:
      return inside ? z.real() * z.real() + factor * z.imag() * z.imag() : factor * std::abs(z);
    default:
      return factor;
  }
}

}  // namespace

double fractal_value(PatternKind k, const scene::PatternParams& q, const math::Vec3& p) {
  const int max = q.iterations > 0 ? q.iterations : 1;
  const Complex point(p.x, p.y), param(q.complex.x, q.complex.y);
  const int exponent = std::max(2, int(q.exponent));
  // mandel: z starts at the point, c is the point; julia: z the point, c the parameter.
  Complex z = point;
  Complex c =
      k == PatternKind::Julia || (k == PatternKind::Magnet && q.magnet_julia) ? param : point;
  if (k == PatternKind::Magnet && !q.magnet_julia) z = 0;
  // The least |z| counts the starting point, except magnet mandel's 0 (measured: interior 1 at
  // its centre <1.693285, 0.69524> gives 5.49e-7).
  double min_abs = k == PatternKind::Magnet && !q.magnet_julia ? HUGE_VAL : std::abs(z);
  const Complex one(1, 0), two(2, 0);
  if (k != PatternKind::Magnet && exponent == 2) {
    // The common case in real arithmetic: std::complex's product checks for infinities and
    // nan on every step, and the least |z| is kept squared (one root at the end).
    double x = z.real(), y = z.imag(), min2 = min_abs * min_abs;
    const double cx = c.real(), cy = c.imag();
    for (int n = 0; n < max; ++n) {
      const double nx = x * x - y * y + cx;
      y = 2 * x * y + cy;
      x = nx;
      const double r2 = x * x + y * y;
      min2 = std::min(min2, r2);
      if (r2 > 4)
        return wrap(orbit_value(q.exterior_type, q.exterior_factor, Complex(x, y),
                                double(n) / max, std::sqrt(min2), false));
    }
    return wrap(
        orbit_value(q.interior_type, q.interior_factor, Complex(x, y), 1, std::sqrt(min2), true));
  }
  for (int n = 0; n < max; ++n) {
    if (k == PatternKind::Magnet) {
      if (q.magnet_type == 2) {
        const Complex a = c - one, b = c - two;
        const Complex num = z * z * z + 3.0 * a * z + a * b;
        const Complex den = 3.0 * z * z + 3.0 * b * z + a * b + one;
        z = num / den;
      } else {
        z = (z * z + c - one) / (two * z + c - two);
      }
      z *= z;
    } else {
      z = (exponent == 2 ? z * z : power(z, exponent)) + c;
    }
    min_abs = std::min(min_abs, std::abs(z));
    // mandel and julia escape past |z| = 2; magnet past |z| = 100 or onto its fixed point 1
    // (|z - 1| < 0.01), both counted as outside (measured: all 2000 probe points agree).
    const bool out = k == PatternKind::Magnet ? std::norm(z) > 1e4 || std::norm(z - one) < 1e-4
                                              : std::norm(z) > 4;
    if (out) {
      return wrap(
          orbit_value(q.exterior_type, q.exterior_factor, z, double(n) / max, min_abs, false));
    }
  }
  return wrap(orbit_value(q.interior_type, q.interior_factor, z, 1, min_abs, true));
}

}  // namespace strale::shading
