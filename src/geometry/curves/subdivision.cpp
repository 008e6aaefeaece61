#include "geometry/curves/subdivision.h"

#include <cmath>
#include <string>

#include "geometry/curves/error.h"

namespace strale::curves {

namespace {

// Neighbour access for closed polygons (indices wrap).
const Vec3& at(std::span<const Vec3> p, long i) {
  const long n = static_cast<long>(p.size());
  return p[((i % n) + n) % n];
}

}  // namespace

std::vector<Vec3> midpoint_step(std::span<const Vec3> p, double m, bool closed) {
  const long n = static_cast<long>(p.size());
  std::vector<Vec3> q;
  q.reserve(2 * n);
  const long edges = closed ? n : n - 1;
  for (long i = 0; i < n; ++i) {
    const bool end = !closed && (i == 0 || i == n - 1);
    q.push_back(end ? p[i] : (at(p, i - 1) + at(p, i) * (m - 2) + at(p, i + 1)) / m);
    if (i < edges) q.push_back((at(p, i) + at(p, i + 1)) * 0.5);
  }
  return q;
}

std::vector<Vec3> chaikin_step(std::span<const Vec3> p, bool closed) {
  const long n = static_cast<long>(p.size());
  std::vector<Vec3> q;
  q.reserve(2 * n + 2);
  const long edges = closed ? n : n - 1;
  if (!closed) q.push_back(p[0]);
  for (long i = 0; i < edges; ++i) {
    const Vec3& a = at(p, i);
    const Vec3& b = at(p, i + 1);
    q.push_back(a * 0.75 + b * 0.25);
    q.push_back(a * 0.25 + b * 0.75);
  }
  if (!closed) q.push_back(p[n - 1]);
  return q;
}

std::vector<Vec3> four_point_step(std::span<const Vec3> p, bool closed, double w) {
  const long n = static_cast<long>(p.size());
  auto get = [&](long i) -> Vec3 {
    if (closed) return at(p, i);
    if (i < 0) return p[0] * 2 - p[1];
    if (i >= n) return p[n - 1] * 2 - p[n - 2];
    return p[i];
  };
  std::vector<Vec3> q;
  q.reserve(2 * n);
  const long edges = closed ? n : n - 1;
  for (long i = 0; i < n; ++i) {
    q.push_back(p[i]);
    if (i < edges) q.push_back((get(i) + get(i + 1)) * (0.5 + w) - (get(i - 1) + get(i + 2)) * w);
  }
  return q;
}

std::vector<Vec3> subdivide(std::span<const Vec3> p, const SubdivisionOptions& o) {
  const size_t need = o.closed ? 3 : 2;
  if (p.size() < need)
    throw CurveError("subdivision: " + std::to_string(p.size()) + " points are too few (need " +
                     std::to_string(need) + (o.closed ? " for a closed polygon)" : ")"));
  for (size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y) || !std::isfinite(p[i].z))
      throw CurveError("subdivision: point " + std::to_string(i) + " is not finite");
  if (o.iterations < 0) throw CurveError("subdivision: negative iteration count");
  if (static_cast<double>(p.size()) * std::pow(2.0, o.iterations) > double(1 << 24))
    throw CurveError("subdivision: " + std::to_string(o.iterations) +
                     " iterations would exceed 2^24 points");
  if (o.scheme == Scheme::Midpoint && (!std::isfinite(o.m) || o.m == 0))
    throw CurveError("subdivision: midpoint parameter M must be finite and non-zero");
  if (!std::isfinite(o.w)) throw CurveError("subdivision: w must be finite");
  std::vector<Vec3> cur(p.begin(), p.end());
  for (int k = 0; k < o.iterations; ++k) {
    switch (o.scheme) {
      case Scheme::Midpoint:
        cur = midpoint_step(cur, o.m, o.closed);
        break;
      case Scheme::Chaikin:
        cur = chaikin_step(cur, o.closed);
        break;
      case Scheme::FourPoint:
        cur = four_point_step(cur, o.closed, o.w);
        break;
    }
  }
  return cur;
}

}  // namespace strale::curves
