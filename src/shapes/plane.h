// Plane: dot(N, P) = d, the notes' Ax + By + Cz + D = 0 with (A, B, C) = N and D = -d.
// Inside is the side opposite the normal, as in POV-Ray.
#pragma once

#include "shapes/shape.h"

namespace strale::shapes {

class Plane final : public Shape {
 public:
  // normal need not be unit length; it is normalised and d scaled with it.
  Plane(const Vec3& normal, double distance);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override;
  const Vec3& normal() const { return normal_; }
  double distance() const { return distance_; }

 protected:
  bool contains(const Vec3& p) const override { return dot(normal_, p) < distance_; }

 private:
  Vec3 normal_;
  double distance_;
};

}  // namespace strale::shapes
