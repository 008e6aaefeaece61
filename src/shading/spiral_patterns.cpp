#include "shading/spiral_patterns.h"

#include <cmath>
#include <numbers>

namespace strale::shading {

namespace {

// Wrapped modulo 1.00001 as POV-Ray does (measured: 1.05 gives 0.04999, 2.55 gives 0.54998).
double wrap(double v) {
  if (v >= 0 && v <= 1) return v;
  const double w = std::fmod(v, 1.00001);
  return w < 0 ? w + 1 : w;
}

double frac(double v) {
  return v - std::floor(v);
}
double triangle(double v) {
  return v < 0.5 ? 2 * v : 2 - 2 * v;
}

// The distance from the z axis, and r + arms turns + z.
void spiral(const scene::PatternParams& q, const math::Vec3& p, double& r, double& along) {
  r = std::sqrt(p.x * p.x + p.y * p.y);
  double turn = std::atan2(p.x, -p.y) / (2 * std::numbers::pi);
  if (turn < 0) turn += 1;
  along = r + q.arms * turn + p.z;
}

}  // namespace

double spiral1_value(const scene::PatternParams& q, const math::Vec3& p) {
  double r, along;
  spiral(q, p, r, along);
  return wrap(along);
}

double spiral2_value(const scene::PatternParams& q, const math::Vec3& p) {
  double r, along;
  spiral(q, p, r, along);
  return wrap(triangle(frac(r)) + triangle(frac(along)));
}

double quilted_value(const scene::PatternParams& q, const math::Vec3& p) {
  const double x = p.x - std::floor(p.x) - 0.5, y = p.y - std::floor(p.y) - 0.5,
               z = p.z - std::floor(p.z) - 0.5;
  const double len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0)) return 0;
  const double l1 = std::fabs(x) + std::fabs(y) + std::fabs(z);
  const double s = 2 * len, r = 2 - s;
  const double curve =
      s * s * s * s + 3 * q.control0 * s * s * r * r + 3 * q.control1 * s * s * s * r;
  // A negative curve (a negative control) shows its magnitude (measured: control0 -0.5).
  return wrap(std::fabs(l1 / len * curve / (24 * std::sqrt(3.0))));
}

}  // namespace strale::shading
