#include "shapes/disc.h"

#include <cmath>

namespace strale::shapes {

Disc::Disc(const Vec3& center, const Vec3& normal, double radius, double hole_radius)
    : Shape(ShapeKind::Disc),
      center_(center),
      normal_(normalize(normal)),
      r2_(radius * radius),
      hole2_(hole_radius * hole_radius),
      radius_(std::fabs(radius)) {}

bool Disc::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  double denom = dot(normal_, ray.direction);
  if (denom == 0) return false;
  double t = dot(normal_, center_ - ray.origin) / denom;
  if (t <= tmin || t >= tmax) return false;
  double d2 = length_squared(ray.at(t) - center_);
  if (d2 > r2_ || d2 < hole2_) return false;
  hit.t = t;
  hit.normal = normal_;
  hit.shape = this;
  return true;
}

void Disc::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  Hit h;
  if (intersect(ray, tmin, math::BBox::kInf, h)) out.push_back(h);
}

BBox Disc::bounds() const {
  Vec3 ext{radius_ * std::sqrt(std::max(0.0, 1 - normal_.x * normal_.x)),
           radius_ * std::sqrt(std::max(0.0, 1 - normal_.y * normal_.y)),
           radius_ * std::sqrt(std::max(0.0, 1 - normal_.z * normal_.z))};
  return {center_ - ext, center_ + ext};
}

}  // namespace strale::shapes
