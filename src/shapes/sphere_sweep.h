// POV-Ray's sphere_sweep: the union of the spheres whose centre and radius move along a spline
// through the given spheres (linear_spline: straight between neighbours; cubic_spline:
// Catmull-Rom, the first and last spheres only shape the ends; b_spline: the uniform cubic
// B-spline of the spheres, which it does not pass through). Outside, the distance to a union
// of balls is the least distance to one of them, min over s of |p - c(s)| - r(s), so the ray
// is sphere-traced on that function (exact steps, never past the surface); inside, its
// negative is a safe step towards the exit. The tolerance is POV-Ray's depth tolerance.
#pragma once

#include <vector>

#include "shapes/shape.h"

namespace strale::shapes {

enum class SweepKind { Linear, BSpline, Cubic };

struct SweepSegment {
  // c(s) = c[0] + c[1] s + c[2] s^2 + c[3] s^3 for s in [0, 1]; likewise the radius.
  Vec3 c[4];
  double r[4] = {};
  bool linear = false;
  BBox box;  // of every sphere of the segment
};

// The segments of `kind` through the spheres (centres and radii).
std::vector<SweepSegment> sweep_segments(SweepKind kind, const std::vector<Vec3>& centers,
                                         const std::vector<double>& radii);

class SphereSweep final : public Shape {
 public:
  SphereSweep(std::vector<SweepSegment> segments, double tolerance);

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return bounds_; }
  // min over the sweep of |p - c(s)| - r(s); `towards` gets the unit vector from the nearest
  // centre to p (the outward normal at the surface).
  double distance(const Vec3& p, Vec3* towards = nullptr) const;

 protected:
  bool contains(const Vec3& p) const override { return distance(p) < 0; }

 private:
  template <class F>
  void crossings(const Ray& ray, double tmin, double tmax, F&& f) const;
  Hit make_hit(const Ray& ray, double t) const;

  std::vector<SweepSegment> segs_;
  double tolerance_;
  BBox bounds_;
};

}  // namespace strale::shapes
