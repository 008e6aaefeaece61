#include "shapes/sphere_sweep.h"

#include <algorithm>
#include <cmath>

namespace strale::shapes {

namespace {

Vec3 curve(const Vec3 (&c)[4], double s) {
  return c[0] + (c[1] + (c[2] + c[3] * s) * s) * s;
}
double curve(const double (&r)[4], double s) {
  return r[0] + (r[1] + (r[2] + r[3] * s) * s) * s;
}

// The extremes over [0, 1] of a cubic's value, for bounds.
void cubic_range(double c0, double c1, double c2, double c3, double& lo, double& hi) {
  auto take = [&](double s) {
    double v = c0 + (c1 + (c2 + c3 * s) * s) * s;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  take(0);
  take(1);
  double a = 3 * c3, b = 2 * c2, k = c1;
  if (a == 0) {
    if (b != 0) take(std::clamp(-k / b, 0.0, 1.0));
    return;
  }
  double disc = b * b - 4 * a * k;
  if (disc < 0) return;
  double q = std::sqrt(disc);
  take(std::clamp((-b - q) / (2 * a), 0.0, 1.0));
  take(std::clamp((-b + q) / (2 * a), 0.0, 1.0));
}

// |p - c(s)| - r(s) along one segment.
double seg_value(const SweepSegment& g, const Vec3& p, double s) {
  return length(p - curve(g.c, s)) - curve(g.r, s);
}

// The s of the segment's sphere nearest to p, least |p - c(s)| - r(s).
double nearest_s(const SweepSegment& g, const Vec3& p) {
  if (g.linear) {
    // Convex in s: the stationary point of the cone between the two spheres, clamped.
    Vec3 e = g.c[1], w = p - g.c[0];
    double L2 = dot(e, e);
    if (!(L2 > 0)) return g.r[1] > 0 ? 1 : 0;
    double L = std::sqrt(L2), q = dot(w, e) / L;
    double m2 = std::max(dot(w, w) - q * q, 0.0), k = g.r[1] / L;
    if (k >= 1) return 1;  // the end sphere holds the others
    if (k <= -1) return 0;
    double u = std::sqrt(m2) * k / std::sqrt(1 - k * k);
    return std::clamp((u + q) / L, 0.0, 1.0);
  }
  // Samples, then golden-section search around the best one.
  constexpr int kSamples = 16;
  int best = 0;
  double best_v = seg_value(g, p, 0);
  for (int i = 1; i <= kSamples; ++i) {
    double v = seg_value(g, p, double(i) / kSamples);
    if (v < best_v) best_v = v, best = i;
  }
  double a = std::max(0, best - 1) / double(kSamples),
         b = std::min(kSamples, best + 1) / double(kSamples);
  constexpr double phi = 0.6180339887498949;
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = seg_value(g, p, x1), f2 = seg_value(g, p, x2);
  for (int it = 0; it < 32; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - phi * (b - a);
      f1 = seg_value(g, p, x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + phi * (b - a);
      f2 = seg_value(g, p, x2);
    }
  }
  double s = 0.5 * (a + b);
  return seg_value(g, p, s) < best_v ? s : best / double(kSamples);
}

}  // namespace

std::vector<SweepSegment> sweep_segments(SweepKind kind, const std::vector<Vec3>& c,
                                         const std::vector<double>& r) {
  std::vector<SweepSegment> out;
  const int n = int(std::min(c.size(), r.size()));
  auto finish = [&](SweepSegment g) {
    double rlo = BBox::kInf, rhi = -BBox::kInf;
    cubic_range(g.r[0], g.r[1], g.r[2], g.r[3], rlo, rhi);
    if (!(rhi > 0)) return;  // no sphere of it has a positive radius
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      double l = BBox::kInf, h = -BBox::kInf;
      cubic_range(g.c[0][a], g.c[1][a], g.c[2][a], g.c[3][a], l, h);
      lo[a] = l - rhi, hi[a] = h + rhi;
    }
    g.box = {lo, hi};
    out.push_back(g);
  };
  if (kind == SweepKind::Linear) {
    for (int i = 0; i + 1 < n; ++i) {
      SweepSegment g;
      g.linear = true;
      g.c[0] = c[i], g.c[1] = c[i + 1] - c[i];
      g.r[0] = r[i], g.r[1] = r[i + 1] - r[i];
      finish(g);
    }
    return out;
  }
  for (int i = 0; i + 3 < n; ++i) {
    SweepSegment g;
    auto set = [&](auto p0, auto p1, auto p2, auto p3, auto& k) {
      if (kind == SweepKind::Cubic) {  // Catmull-Rom from p1 to p2
        k[0] = p1, k[1] = (p2 - p0) * 0.5, k[2] = p0 - p1 * 2.5 + p2 * 2 - p3 * 0.5;
        k[3] = (p3 - p0) * 0.5 + (p1 - p2) * 1.5;
      } else {  // the uniform cubic B-spline
        k[0] = (p0 + p1 * 4 + p2) / 6, k[1] = (p2 - p0) * 0.5, k[2] = (p0 + p2) * 0.5 - p1;
        k[3] = (p3 - p0) / 6 + (p1 - p2) * 0.5;
      }
    };
    set(c[i], c[i + 1], c[i + 2], c[i + 3], g.c);
    set(r[i], r[i + 1], r[i + 2], r[i + 3], g.r);
    finish(g);
  }
  return out;
}

SphereSweep::SphereSweep(std::vector<SweepSegment> segments, double tolerance)
    : Shape(ShapeKind::SphereSweep), segs_(std::move(segments)) {
  for (const SweepSegment& g : segs_) bounds_.extend(g.box);
  double size = bounds_.empty() ? 1 : length(bounds_.size());
  // POV-Ray's depth tolerance, but never below what doubles resolve at this size.
  tolerance_ = std::max(std::fabs(tolerance), 1e-10 * size);
}

double SphereSweep::distance(const Vec3& p, Vec3* towards) const {
  double best = BBox::kInf;
  Vec3 dir{0, 1, 0};
  for (const SweepSegment& g : segs_) {
    // A segment whose box is farther than the best so far cannot be nearer.
    Vec3 out = max(max(g.box.lo - p, p - g.box.hi), Vec3(0, 0, 0));
    if (length(out) > best) continue;
    double s = nearest_s(g, p);
    Vec3 v = p - curve(g.c, s);
    double len = length(v), d = len - curve(g.r, s);
    if (d < best) {
      best = d;
      if (len > 0) dir = v / len;
    }
  }
  if (towards) *towards = dir;
  return best;
}

template <class F>
void SphereSweep::crossings(const Ray& ray, double tmin, double tmax, F&& f) const {
  double dlen = length(ray.direction);
  if (!(dlen > 0) || segs_.empty()) return;
  Vec3 inv{1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z};
  double t0 = tmin, t1 = tmax;
  if (!bounds_.intersect(ray.origin, inv, t0, t1)) return;
  const double tol = tolerance_ / dlen;  // in t
  // Each step is the distance to the surface (outside) or a lower bound of it (inside), so a
  // step can only cross the surface when it is the minimum one, the tolerance.
  double prev = t0, t = t0;
  bool inside = distance(ray.at(t)) < 0;
  for (int step = 0; step < 20000; ++step) {
    double d = distance(ray.at(t));
    if ((d < 0) != inside) {
      double lo = prev, hi = t;  // the crossing, to well within the tolerance
      for (int it = 0; it < 60 && hi - lo > 1e-3 * tol; ++it) {
        double mid = 0.5 * (lo + hi);
        if ((distance(ray.at(mid)) < 0) == inside)
          lo = mid;
        else
          hi = mid;
      }
      double hit = 0.5 * (lo + hi);
      if (hit > tmin && hit < tmax && !f(hit)) return;
      inside = !inside;
      prev = t = hi;
      continue;
    }
    if (t >= t1) break;
    prev = t;
    t = std::min(t + std::max(std::fabs(d) / dlen, tol), t1);
  }
}

Hit SphereSweep::make_hit(const Ray& ray, double t) const {
  Hit h;
  h.t = t;
  distance(ray.at(t), &h.normal);
  h.shape = this;
  return h;
}

bool SphereSweep::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  return first_crossing([&](double lo, double hi, auto&& f) { crossings(ray, lo, hi, f); },
                        [&](double t) { return make_hit(ray, t); }, tmin, tmax, hit);
}

void SphereSweep::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  every_crossing([&](double lo, double hi, auto&& f) { crossings(ray, lo, hi, f); },
                 [&](double t) { return make_hit(ray, t); }, tmin, out);
}

}  // namespace strale::shapes
