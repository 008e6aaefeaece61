// Flat triangle (Moller-Trumbore); it has no inside.
#pragma once

#include "shapes/shape.h"

namespace strale::shapes {

class Triangle final : public Shape {
 public:
  Triangle(const Vec3& a, const Vec3& b, const Vec3& c);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override;

  // Barycentric hit test shared with the smooth triangle: t, u (weight of b), v (weight of c).
  static bool hit_uv(const Vec3& a, const Vec3& e1, const Vec3& e2, const Ray& ray, double tmin,
                     double tmax, double& t, double& u, double& v);

 protected:
  bool contains(const Vec3&) const override { return false; }

 private:
  Vec3 a_, e1_, e2_, normal_;
};

}  // namespace strale::shapes
