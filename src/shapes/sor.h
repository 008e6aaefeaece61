// POV-Ray's sor (surface of revolution): between consecutive inner points the squared radius
// is a cubic in the height, w(y) = r^2, through the two points' r^2 with the slopes of r^2
// their neighbours give (the first and last points only shape the end slopes). Along a ray
// x^2 + z^2 = w(y) is then a cubic in t per segment. Caps close the ends unless open.
#pragma once

#include <vector>

#include "math/vec.h"
#include "shapes/shape.h"

namespace strale::shapes {

class Sor final : public Shape {
 public:
  // `points` (radius, height) as the SDL checked them (at least 4, heights increasing).
  Sor(const std::vector<Vec2>& points, bool open);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return bounds_; }
  // POV-Ray 3.7's (measured): u around y from +x towards +z, v = (segment + s) / segments with
  // s linear in the height; the caps take v = 0 and 1.
  Vec2 surface_uv(const Vec3&, const Vec3&, const Hit& hit) const override { return hit.uv; }
  // r^2 at height y (0 outside the heights).
  double radius2(double y) const;

 protected:
  bool contains(const Vec3& p) const override;

 private:
  struct Segment {
    double y0, y1;
    double w[4];  // r^2 = w0 + w1 y + w2 y^2 + w3 y^3
  };
  void hits(const Ray& ray, double tmin, double tmax, std::vector<Hit>& out) const;
  const Segment* segment_at(double y) const;

  std::vector<Segment> segs_;
  double bottom_ = 0, top_ = 0, r2_bottom_ = 0, r2_top_ = 0;
  bool open_;
  BBox bounds_;
};

}  // namespace strale::shapes
