#include "shapes/sor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shapes/small_roots.h"

namespace strale::shapes {

namespace {

double cubic(const double (&w)[4], double y) {
  return w[0] + y * (w[1] + y * (w[2] + y * w[3]));
}

}  // namespace

Sor::Sor(const std::vector<Vec2>& p, bool open) : Shape(ShapeKind::Sor), open_(open) {
  const int n = int(p.size());
  if (n < 4) return;
  double rmax2 = 0;
  for (int i = 1; i + 2 < n; ++i) {
    double y0 = p[i].y, y1 = p[i + 1].y;
    if (!(y1 > y0)) continue;
    double w0 = p[i].x * p[i].x, w1 = p[i + 1].x * p[i + 1].x;
    // The slopes of r^2 at both ends, from the neighbours on either side.
    double m0 = (w1 - p[i - 1].x * p[i - 1].x) / (y1 - p[i - 1].y);
    double m1 = (p[i + 2].x * p[i + 2].x - w0) / (p[i + 2].y - y0);
    // Hermite in u = (y - y0) / h, then expanded in y.
    double h = y1 - y0;
    double a = 2 * (w0 - w1) + h * (m0 + m1);      // u^3
    double b = 3 * (w1 - w0) - h * (2 * m0 + m1);  // u^2
    double c = h * m0, d = w0;                     // u, 1
    // u = (y - y0) / h: expand a u^3 + b u^2 + c u + d.
    double k = 1 / h, s = -y0 / h;  // u = k y + s
    Segment seg;
    seg.y0 = y0, seg.y1 = y1;
    seg.w[3] = a * k * k * k;
    seg.w[2] = 3 * a * k * k * s + b * k * k;
    seg.w[1] = 3 * a * k * s * s + 2 * b * k * s + c * k;
    seg.w[0] = a * s * s * s + b * s * s + c * s + d;
    segs_.push_back(seg);
    // The largest r^2 over the segment: at an end or where the derivative vanishes.
    rmax2 = std::max({rmax2, w0, w1});
    double da = 3 * a, db = 2 * b, dc = c, disc = db * db - 4 * da * dc;
    if (da != 0 && disc >= 0) {
      for (double sg : {-1.0, 1.0}) {
        double u = (-db + sg * std::sqrt(disc)) / (2 * da);
        if (u > 0 && u < 1) rmax2 = std::max(rmax2, ((a * u + b) * u + c) * u + d);
      }
    } else if (da == 0 && db != 0) {
      double u = -dc / db;
      if (u > 0 && u < 1) rmax2 = std::max(rmax2, ((a * u + b) * u + c) * u + d);
    }
  }
  if (segs_.empty()) return;
  bottom_ = segs_.front().y0, top_ = segs_.back().y1;
  r2_bottom_ = p[1].x * p[1].x, r2_top_ = p[n - 2].x * p[n - 2].x;
  double r = std::sqrt(rmax2);
  bounds_ = {{-r, bottom_, -r}, {r, top_, r}};
}

const Sor::Segment* Sor::segment_at(double y) const {
  for (const Segment& s : segs_)
    if (y >= s.y0 && y <= s.y1) return &s;
  return nullptr;
}

double Sor::radius2(double y) const {
  const Segment* s = segment_at(y);
  return s ? cubic(s->w, y) : 0;
}

bool Sor::contains(const Vec3& p) const {
  const Segment* s = segment_at(p.y);
  return s && p.x * p.x + p.z * p.z < cubic(s->w, p.y);
}

void Sor::hits(const Ray& ray, double tmin, double tmax, std::vector<Hit>& out) const {
  if (segs_.empty()) return;
  Vec3 inv{1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z};
  double b0 = tmin, b1 = tmax;
  Vec3 pad = (bounds_.hi - bounds_.lo) * 1e-9 + Vec3(1e-12, 1e-12, 1e-12);
  BBox box{bounds_.lo - pad, bounds_.hi + pad};
  if (!box.intersect(ray.origin, inv, b0, b1)) return;
  const Vec3 &o = ray.origin, &d = ray.direction;
  auto push = [&](double t, const Vec3& n, double v) {
    Hit h;
    h.t = t;
    h.normal = n;
    h.shape = this;
    Vec3 p = ray.at(t);
    double u = std::atan2(p.z, p.x) / (2 * std::numbers::pi);
    h.uv = {u < 0 ? u + 1 : u, v};
    out.push_back(h);
  };
  double A = d.x * d.x + d.z * d.z;
  for (size_t si = 0; si < segs_.size(); ++si) {
    const Segment& s = segs_[si];
    // The t range where the ray is within the segment's heights.
    double lo = std::max(tmin, b0), hi = std::min(tmax, b1);
    if (d.y != 0) {
      double ta = (s.y0 - o.y) / d.y, tb = (s.y1 - o.y) / d.y;
      lo = std::max(lo, std::min(ta, tb));
      hi = std::min(hi, std::max(ta, tb));
    } else if (!(o.y >= s.y0 && o.y <= s.y1)) {
      continue;
    }
    if (!(lo < hi)) continue;
    // Polynomial in t' = t - lo (origin moved to the range start for small coefficients).
    Vec3 q = ray.at(lo);
    double Bq = 2 * (q.x * d.x + q.z * d.z), Cq = q.x * q.x + q.z * q.z;
    // w(y) with y = q.y + d.y t': the cubic's Taylor coefficients at q.y.
    double y = q.y;
    double w0 = cubic(s.w, y), w1 = s.w[1] + y * (2 * s.w[2] + 3 * s.w[3] * y),
           w2 = s.w[2] + 3 * s.w[3] * y, w3 = s.w[3];
    double dy = d.y;
    const double poly[4] = {Cq - w0, Bq - w1 * dy, A - w2 * dy * dy, -w3 * dy * dy * dy};
    double roots[kMaxSmallDegree];
    int nr = small_real_roots(poly, 3, 0, hi - lo, roots);
    for (int i = 0; i < nr; ++i) {
      double t = lo + roots[i];
      Vec3 p = ray.at(t);
      double dw = s.w[1] + p.y * (2 * s.w[2] + 3 * s.w[3] * p.y);
      Vec3 n{2 * p.x, -dw, 2 * p.z};
      double len = length(n);
      double v = (double(si) + (p.y - s.y0) / (s.y1 - s.y0)) / double(segs_.size());
      push(t, len > 0 ? n / len : Vec3(0, 1, 0), v);
    }
  }
  if (!open_ && d.y != 0) {
    for (int k = 0; k < 2; ++k) {
      double y = k ? top_ : bottom_, r2 = k ? r2_top_ : r2_bottom_;
      double t = (y - o.y) / d.y;
      if (!(t > tmin && t < tmax)) continue;
      Vec3 p = ray.at(t);
      if (p.x * p.x + p.z * p.z < r2) push(t, Vec3(0, k ? 1 : -1, 0), k ? 1.0 : 0.0);
    }
  }
}

bool Sor::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  return nearest_hit([&](std::vector<Hit>& out) { hits(ray, tmin, tmax, out); }, hit);
}

void Sor::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  hits(ray, tmin, BBox::kInf, out);
}

}  // namespace strale::shapes
