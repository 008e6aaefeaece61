// POV-Ray's superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, inside
// where the left side is below 1, within the unit cube. Along a ray the function is smooth
// except where a coordinate or |x| - |y| changes sign, so the ray is cut there, each piece is
// sampled for sign changes and each change bisected.
#pragma once

#include "shapes/shape.h"

namespace strale::shapes {

class Superellipsoid final : public Shape {
 public:
  Superellipsoid(double e, double n);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  // The function minus 1 (negative inside) and its gradient.
  double value(const Vec3& p) const;
  Vec3 gradient(const Vec3& p) const;

 protected:
  bool contains(const Vec3& p) const override { return value(p) < 0; }

 private:
  template <class F>
  void crossings(const Ray& ray, double tmin, double tmax, F&& f) const;
  Hit make_hit(const Ray& ray, double t) const;

  double e_, n_;
};

}  // namespace strale::shapes
