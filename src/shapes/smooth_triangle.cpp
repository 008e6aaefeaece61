#include "shapes/smooth_triangle.h"

#include "shapes/triangle.h"

namespace strale::shapes {

SmoothTriangle::SmoothTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& na,
                               const Vec3& nb, const Vec3& nc)
    : Shape(ShapeKind::SmoothTriangle),
      a_(a),
      e1_(b - a),
      e2_(c - a),
      na_(normalize(na)),
      nb_(normalize(nb)),
      nc_(normalize(nc)) {
  flat_ = normalize(cross(e1_, e2_));
}

bool SmoothTriangle::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  double t, u, v;
  if (!Triangle::hit_uv(a_, e1_, e2_, ray, tmin, tmax, t, u, v)) return false;
  hit.t = t;
  Vec3 n = normalize(na_ * (1 - u - v) + nb_ * u + nc_ * v);
  hit.normal = length_squared(n) > 0 ? n : flat_;
  hit.shape = this;
  return true;
}

void SmoothTriangle::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  Hit h;
  if (intersect(ray, tmin, math::BBox::kInf, h)) out.push_back(h);
}

BBox SmoothTriangle::bounds() const {
  BBox b;
  b.extend(a_);
  b.extend(a_ + e1_);
  b.extend(a_ + e2_);
  return b;
}

}  // namespace strale::shapes
