// POV-Ray's polygon: points in one plane forming one or more closed loops (a loop closes when
// its first point repeats). A point is inside by the even-odd rule over the edges of all loops,
// so holes and concave outlines work.
#pragma once

#include <vector>

#include "math/vec.h"
#include "shapes/shape.h"

namespace strale::shapes {

class Polygon final : public Shape {
 public:
  explicit Polygon(const std::vector<Vec3>& points);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return bounds_; }
  bool degenerate() const { return edges_.empty(); }

  // Even-odd test of a point already in the polygon's plane (exposed for tests).
  bool inside_2d(const Vec3& p) const;

 protected:
  bool contains(const Vec3&) const override { return false; }

 private:
  struct Edge {
    math::Vec2 a, b;
  };
  math::Vec2 project(const Vec3& p) const { return {p[ax0_], p[ax1_]}; }

  std::vector<Edge> edges_;
  Vec3 normal_;
  double distance_ = 0;
  int ax0_ = 0, ax1_ = 1;  // the two axes kept when projecting to 2D
  BBox bounds_;
};

}  // namespace strale::shapes
