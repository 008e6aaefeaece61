#include "gi/hemicube.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace strale::gi {

namespace {

// Any unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
  const Vec3 a = std::fabs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalize(cross(n, a));
}

// Face f's axes in the local frame (X, Y along the element, Z along its normal): a point's
// face coordinates are (u, v, w) = (dot(U, p), dot(V, p), dot(W, p)), projected to (u/w, v/w).
// Face 0 is the top; 1..4 are the sides, whose v is the height above the element (0..1).
struct FaceAxes {
  Vec3 u, v, w;
};
constexpr FaceAxes kFaces[5] = {
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
    {{0, 1, 0}, {0, 0, 1}, {-1, 0, 0}}, {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
};

}  // namespace

Hemicube::Hemicube(int resolution) : res_(std::max(2, resolution & ~1)) {
  const double d = 2.0 / res_, dA = d * d;
  top_delta_.resize(std::size_t(res_) * res_);
  side_delta_.resize(std::size_t(res_) * (res_ / 2));
  for (int j = 0; j < res_; ++j) {
    for (int i = 0; i < res_; ++i) {
      const double u = -1 + (i + 0.5) * d, v = -1 + (j + 0.5) * d;
      const double r = u * u + v * v + 1;
      top_delta_[std::size_t(j) * res_ + i] = dA / (std::numbers::pi * r * r);
    }
  }
  for (int j = 0; j < res_ / 2; ++j) {
    for (int i = 0; i < res_; ++i) {
      const double u = -1 + (i + 0.5) * d, h = (j + 0.5) * d;
      const double r = u * u + h * h + 1;
      side_delta_[std::size_t(j) * res_ + i] = h * dA / (std::numbers::pi * r * r);
    }
  }
}

double Hemicube::total() const {
  double s = 0;
  for (double v : top_delta_) s += v;
  for (double v : side_delta_) s += 4 * v;
  return s;
}

double Hemicube::row(const Model& model, const Vec3& at, const Vec3& n, long self,
                     std::vector<double>& row) {
  const Vec3 tx = perpendicular(n), ty = cross(n, tx);
  // Elements in the local frame, cut to the half-space above the element, once.
  std::vector<Poly> local(model.size());
  for (Index j = 0; j < model.size(); ++j) {
    if (long(j) == self) continue;
    // Only an element's front radiates: one seen from behind is culled (the two sides of a
    // thin surface lie on each other, and the depth buffer could not tell them apart).
    const Element& ej = model.elements[j];
    if (dot(ej.normal, at - ej.center) <= 0) continue;
    const Poly p = model.polygon(j);
    Poly q;
    for (int k = 0; k < p.n; ++k) {
      const Vec3 r = p[k] - at;
      q.push({dot(r, tx), dot(r, ty), dot(r, n)});
    }
    local[j] = clip_above(q, {0, 0, 1e-9}, {0, 0, 1});
  }
  double missed = 0;
  for (int f = 0; f < 5; ++f) {
    const FaceAxes& ax = kFaces[f];
    const int rows = f == 0 ? res_ : res_ / 2;
    const double v0 = f == 0 ? -1.0 : 0.0;
    const double scale = res_ / 2.0;
    depth_.assign(std::size_t(rows) * res_, std::numeric_limits<float>::infinity());
    item_.assign(std::size_t(rows) * res_, -1);
    for (Index j = 0; j < model.size(); ++j) {
      const Poly& lp = local[j];
      if (lp.n < 3) continue;
      // Face coordinates, cut to the face's pyramid: w > 0 and |u|, |v - v0 ...| within it.
      Poly q;
      for (int k = 0; k < lp.n; ++k) q.push({dot(ax.u, lp[k]), dot(ax.v, lp[k]), dot(ax.w, lp[k])});
      q = clip_above(q, {0, 0, 1e-12}, {0, 0, 1});
      q = clip_above(q, {}, {-1, 0, 1});             // u <= w
      q = clip_above(q, {}, {1, 0, 1});              // -u <= w
      q = clip_above(q, {}, {0, -1, 1});             // v <= w
      if (f == 0) q = clip_above(q, {}, {0, 1, 1});  // -v <= w (sides: v >= 0 already)
      if (q.n < 3) continue;
      // The plane of the polygon in face coordinates gives each pixel ray's depth exactly.
      const Vec3 m = vector_area2(q);
      const double mq = dot(m, q[0]);
      if (mq == 0) continue;  // seen edge-on
      double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
      Vec3 s[Poly::kMax];
      for (int k = 0; k < q.n; ++k) {
        s[k] = {q[k].x / q[k].z, q[k].y / q[k].z, 0};
        x_lo = std::min(x_lo, s[k].x);
        x_hi = std::max(x_hi, s[k].x);
        y_lo = std::min(y_lo, s[k].y);
        y_hi = std::max(y_hi, s[k].y);
      }
      // Orientation of the projected polygon, for the inside test by edge functions.
      double signed2 = 0;
      for (int k = 0; k < q.n; ++k) {
        const Vec3 &a = s[k], &b = s[(k + 1) % q.n];
        signed2 += a.x * b.y - b.x * a.y;
      }
      const double orient = signed2 >= 0 ? 1 : -1;
      const int i0 = std::max(0, int(std::floor((x_lo + 1) * scale - 0.5)));
      const int i1 = std::min(res_ - 1, int(std::ceil((x_hi + 1) * scale - 0.5)));
      const int j0 = std::max(0, int(std::floor((y_lo - v0) * scale - 0.5)));
      const int j1 = std::min(rows - 1, int(std::ceil((y_hi - v0) * scale - 0.5)));
      for (int pj = j0; pj <= j1; ++pj) {
        const double py = v0 + (pj + 0.5) / scale;
        for (int pi = i0; pi <= i1; ++pi) {
          const double px = -1 + (pi + 0.5) / scale;
          bool inside = true;
          for (int k = 0; k < q.n && inside; ++k) {
            const Vec3 &a = s[k], &b = s[(k + 1) % q.n];
            inside = orient * ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) >= 0;
          }
          if (!inside) continue;
          const double t = mq / (m.x * px + m.y * py + m.z);
          const std::size_t at_pixel = std::size_t(pj) * res_ + pi;
          if (t > 0 && t < depth_[at_pixel]) {
            depth_[at_pixel] = float(t);
            item_[at_pixel] = int(j);
          }
        }
      }
    }
    const std::vector<double>& delta = f == 0 ? top_delta_ : side_delta_;
    for (std::size_t k = 0; k < item_.size(); ++k) {
      if (item_[k] >= 0)
        row[item_[k]] += delta[k];
      else
        missed += delta[k];
    }
  }
  return missed;
}

}  // namespace strale::gi
