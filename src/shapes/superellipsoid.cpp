#include "shapes/superellipsoid.h"

#include <algorithm>
#include <cmath>

namespace strale::shapes {

namespace {

// Below this an exponent parameter makes the powers overflow or vanish: POV-Ray clamps too.
constexpr double kMinExponent = 1e-4;
constexpr int kSamples = 24;  // per piece of the ray between the cutting planes

}  // namespace

Superellipsoid::Superellipsoid(double e, double n)
    : Shape(ShapeKind::Superellipsoid),
      e_(std::max(std::fabs(e), kMinExponent)),
      n_(std::max(std::fabs(n), kMinExponent)) {}

double Superellipsoid::value(const Vec3& p) const {
  double x = std::fabs(p.x), y = std::fabs(p.y), z = std::fabs(p.z);
  // Scaled by the larger of |x| and |y| so that large exponents do not underflow.
  double m = std::max(x, y);
  double xy = 0;
  if (m > 0) {
    double s = std::pow(x / m, 2 / e_) + std::pow(y / m, 2 / e_);
    xy = std::pow(m, 2 / n_) * std::pow(s, e_ / n_);
  }
  return xy + std::pow(z, 2 / n_) - 1;
}

Vec3 Superellipsoid::gradient(const Vec3& p) const {
  constexpr double tiny = 1e-12;
  double x = std::max(std::fabs(p.x), tiny), y = std::max(std::fabs(p.y), tiny),
         z = std::max(std::fabs(p.z), tiny);
  // The same scaling as value(): with m = max(|x|, |y|), a = (x/m)^(2/e), b = (y/m)^(2/e),
  // d/dx (a + b)^(e/n) m^(2/n) = (2/n) m^(2/n) (a + b)^(e/n - 1) a / x.
  double m = std::max(x, y);
  double a = std::pow(x / m, 2 / e_), b = std::pow(y / m, 2 / e_);
  double k = (2 / n_) * std::pow(m, 2 / n_) * std::pow(a + b, e_ / n_ - 1);
  Vec3 g{k * a / x, k * b / y, (2 / n_) * std::pow(z, 2 / n_) / z};
  return {std::copysign(g.x, p.x), std::copysign(g.y, p.y), std::copysign(g.z, p.z)};
}

template <class F>
void Superellipsoid::crossings(const Ray& ray, double tmin, double tmax, F&& f) const {
  Vec3 inv{1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z};
  double t0 = tmin, t1 = tmax;
  BBox box{{-1 - 1e-9, -1 - 1e-9, -1 - 1e-9}, {1 + 1e-9, 1 + 1e-9, 1 + 1e-9}};
  if (!box.intersect(ray.origin, inv, t0, t1)) return;
  // The cuts: the coordinate planes and the planes |x| = |y|.
  double cuts[8];
  int nc = 0;
  cuts[nc++] = t0;
  const Vec3 &o = ray.origin, &d = ray.direction;
  auto cut = [&](double num, double den) {
    if (den == 0) return;
    double t = num / den;
    if (t > t0 && t < t1) cuts[nc++] = t;
  };
  cut(-o.x, d.x);
  cut(-o.y, d.y);
  cut(-o.z, d.z);
  cut(-(o.x - o.y), d.x - d.y);
  cut(-(o.x + o.y), d.x + d.y);
  cuts[nc++] = t1;
  for (int i = 1; i < nc; ++i)  // insertion sort of at most 7 values
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  for (int c = 0; c + 1 < nc; ++c) {
    double a = cuts[c], b = cuts[c + 1];
    if (!(b > a)) continue;
    double ta = a, fa = value(ray.at(ta));
    for (int i = 1; i <= kSamples; ++i) {
      double tb = i == kSamples ? b : a + (b - a) * i / kSamples;
      double fb = value(ray.at(tb));
      if ((fa < 0) != (fb < 0)) {
        double lo = ta, hi = tb, flo = fa;
        for (int it = 0; it < 80; ++it) {
          double mid = 0.5 * (lo + hi);
          if (!(mid > lo && mid < hi)) break;
          double fm = value(ray.at(mid));
          if ((fm < 0) == (flo < 0))
            lo = mid, flo = fm;
          else
            hi = mid;
        }
        double t = 0.5 * (lo + hi);
        if (t > tmin && t < tmax && !f(t)) return;
      }
      ta = tb, fa = fb;
    }
  }
}

Hit Superellipsoid::make_hit(const Ray& ray, double t) const {
  Hit h;
  h.t = t;
  Vec3 g = gradient(ray.at(t));
  double len = length(g);
  h.normal = len > 0 && std::isfinite(len) ? g / len : -normalize(ray.direction);
  h.shape = this;
  return h;
}

bool Superellipsoid::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  return first_crossing([&](double lo, double hi, auto&& f) { crossings(ray, lo, hi, f); },
                        [&](double t) { return make_hit(ray, t); }, tmin, tmax, hit);
}

void Superellipsoid::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  every_crossing([&](double lo, double hi, auto&& f) { crossings(ray, lo, hi, f); },
                 [&](double t) { return make_hit(ray, t); }, tmin, out);
}

}  // namespace strale::shapes
