#include "gi/polygon.h"

namespace strale::gi {

Poly::Poly(std::initializer_list<Vec3> points) {
  for (const Vec3& v : points) push(v);
}

Vec3 vector_area2(const Poly& poly) {
  Vec3 s;
  for (int i = 0; i < poly.n; ++i) s += cross(poly[i], poly[(i + 1) % poly.n]);
  return s;
}

double area(const Poly& poly) {
  return 0.5 * length(vector_area2(poly));
}

Vec3 unit_normal(const Poly& poly) {
  return normalize(vector_area2(poly));
}

Vec3 centroid(const Poly& poly) {
  // Triangles of a fan weighted by their (signed, along the normal) areas.
  const Vec3 n = vector_area2(poly);
  Vec3 sum;
  double total = 0;
  for (int i = 1; i + 1 < poly.n; ++i) {
    double w = dot(cross(poly[i] - poly[0], poly[i + 1] - poly[0]), n);
    sum += (poly[0] + poly[i] + poly[i + 1]) * (w / 3.0);
    total += w;
  }
  if (total == 0) {
    for (int i = 0; i < poly.n; ++i) sum += poly[i];
    return poly.n ? sum / poly.n : sum;
  }
  return sum / total;
}

Poly clip_above(const Poly& poly, const Vec3& origin, const Vec3& n) {
  Poly out;
  for (int i = 0; i < poly.n; ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.n];
    double da = dot(n, a - origin), db = dot(n, b - origin);
    if (da >= 0) out.push(a);
    if ((da >= 0) != (db >= 0)) out.push(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Poly reversed(const Poly& poly) {
  Poly out;
  for (int i = poly.n - 1; i >= 0; --i) out.push(poly[i]);
  return out;
}

int quadrature(const Poly& poly, bool dense, std::array<QuadraturePoint, 7 * Poly::kMax>& out) {
  int count = 0;
  for (int i = 1; i + 1 < poly.n; ++i) {
    const Vec3 &a = poly[0], &b = poly[i], &c = poly[i + 1];
    const double A = 0.5 * length(cross(b - a, c - a));
    if (!dense) {
      // Midpoints of the edges: exact for quadratics.
      out[count++] = {(a + b) * 0.5, A / 3};
      out[count++] = {(b + c) * 0.5, A / 3};
      out[count++] = {(c + a) * 0.5, A / 3};
      continue;
    }
    // Radon's 7-point rule (degree 5).
    const double s15 = std::sqrt(15.0);
    const double a1 = (6 - s15) / 21, b1 = (9 + 2 * s15) / 21;
    const double a2 = (6 + s15) / 21, b2 = (9 - 2 * s15) / 21;
    const double w0 = 9.0 / 40, w1 = (155 - s15) / 1200, w2 = (155 + s15) / 1200;
    auto at = [&](double u, double v, double w) { return a * u + b * v + c * w; };
    out[count++] = {at(1.0 / 3, 1.0 / 3, 1.0 / 3), A * w0};
    out[count++] = {at(b1, a1, a1), A * w1};
    out[count++] = {at(a1, b1, a1), A * w1};
    out[count++] = {at(a1, a1, b1), A * w1};
    out[count++] = {at(b2, a2, a2), A * w2};
    out[count++] = {at(a2, b2, a2), A * w2};
    out[count++] = {at(a2, a2, b2), A * w2};
  }
  return count;
}

}  // namespace strale::gi
