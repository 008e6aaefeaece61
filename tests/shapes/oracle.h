// A brute-force oracle for implicit shapes: the sign changes of f along a ray, found by dense
// sampling and bisection, to check the closed-form and polynomial intersections against.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "math/ray.h"
#include "math/vec.h"

namespace strale::shapes::test {

// Parameters t in (t0, t1) where f(ray.at(t)) changes sign, sampled every `step`.
inline std::vector<double> sign_changes(const std::function<double(const math::Vec3&)>& f,
                                        const math::Ray& ray, double t0, double t1, double step) {
  std::vector<double> out;
  double a = t0, fa = f(ray.at(a));
  for (double b = t0 + step; a < t1; b += step) {
    if (b > t1) b = t1;
    double fb = f(ray.at(b));
    if ((fa < 0) != (fb < 0)) {
      double lo = a, hi = b, flo = fa;
      for (int i = 0; i < 60; ++i) {
        double m = 0.5 * (lo + hi), fm = f(ray.at(m));
        if ((fm < 0) == (flo < 0))
          lo = m, flo = fm;
        else
          hi = m;
      }
      out.push_back(0.5 * (lo + hi));
    }
    a = b, fa = fb;
  }
  return out;
}

// A small deterministic generator, so the tests see the same rays every run.
struct Lcg {
  unsigned long long s = 12345;
  double next() {  // in [0, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 53);
  }
  double in(double lo, double hi) { return lo + (hi - lo) * next(); }
  math::Vec3 vec(double lo, double hi) { return {in(lo, hi), in(lo, hi), in(lo, hi)}; }
};

}  // namespace strale::shapes::test
