#include "shapes/triangle.h"

#include <cmath>

namespace strale::shapes {

Triangle::Triangle(const Vec3& a, const Vec3& b, const Vec3& c)
    : Shape(ShapeKind::Triangle), a_(a), e1_(b - a), e2_(c - a) {
  normal_ = normalize(cross(e1_, e2_));
}

bool Triangle::hit_uv(const Vec3& a, const Vec3& e1, const Vec3& e2, const Ray& ray, double tmin,
                      double tmax, double& t, double& u, double& v) {
  Vec3 p = cross(ray.direction, e2);
  double det = dot(e1, p);
  if (det == 0) return false;
  double inv = 1 / det;
  Vec3 s = ray.origin - a;
  u = dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  Vec3 q = cross(s, e1);
  v = dot(ray.direction, q) * inv;
  if (v < 0 || u + v > 1) return false;
  t = dot(e2, q) * inv;
  return t > tmin && t < tmax;
}

bool Triangle::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  double t, u, v;
  if (!hit_uv(a_, e1_, e2_, ray, tmin, tmax, t, u, v)) return false;
  hit.t = t;
  hit.normal = normal_;
  hit.shape = this;
  return true;
}

void Triangle::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  Hit h;
  if (intersect(ray, tmin, math::BBox::kInf, h)) out.push_back(h);
}

BBox Triangle::bounds() const {
  BBox b;
  b.extend(a_);
  b.extend(a_ + e1_);
  b.extend(a_ + e2_);
  return b;
}

}  // namespace strale::shapes
