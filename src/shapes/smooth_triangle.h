// Triangle with per-vertex normals interpolated by the barycentric weights.
#pragma once

#include "shapes/shape.h"

namespace strale::shapes {

class SmoothTriangle final : public Shape {
 public:
  SmoothTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& na, const Vec3& nb,
                 const Vec3& nc);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override;

 protected:
  bool contains(const Vec3&) const override { return false; }

 private:
  Vec3 a_, e1_, e2_, na_, nb_, nc_, flat_;
};

}  // namespace strale::shapes
