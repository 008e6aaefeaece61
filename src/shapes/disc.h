// Disc: the part of the plane through center with the given normal between hole_radius and
// radius. Inside is the half-space opposite the normal, as for POV-Ray's disc.
#pragma once

#include "shapes/shape.h"

namespace strale::shapes {

class Disc final : public Shape {
 public:
  Disc(const Vec3& center, const Vec3& normal, double radius, double hole_radius);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override;

 protected:
  bool contains(const Vec3& p) const override { return dot(normal_, p - center_) < 0; }

 private:
  Vec3 center_, normal_;
  double r2_, hole2_, radius_;
};

}  // namespace strale::shapes
