// clipped_by and bounded_by as POV-Ray draws them. Clipped: only the parts of a shape's surface
// inside every clipping shape are kept (the cut stays open), and its inside is the shape's
// inside within the clip. Bounded: the shape is tested only by rays that meet its bounding
// shapes; its bounds are theirs (an unbounded polynomial bounded_by a box becomes finite).
#pragma once

#include <memory>
#include <vector>

#include "shapes/shape.h"

namespace strale::shapes {

// A shape with a list of other shapes that limit it; its bounds are common to all of them.
class Limited : public Shape {
 public:
  BBox bounds() const override { return bounds_; }
  void set_tag(uint32_t t) override {
    tag = t;
    child_->set_tag(t);  // hits name the limited shape
  }

 protected:
  Limited(std::unique_ptr<Shape> child, std::vector<std::unique_ptr<Shape>> limits);

  std::unique_ptr<Shape> child_;
  std::vector<std::unique_ptr<Shape>> limits_;
  BBox bounds_;
};

class Clipped final : public Limited {
 public:
  Clipped(std::unique_ptr<Shape> child, std::vector<std::unique_ptr<Shape>> clips)
      : Limited(std::move(child), std::move(clips)) {}

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;

 protected:
  bool contains(const Vec3& p) const override { return child_->inside(p) && kept(p); }

 private:
  bool kept(const Vec3& p) const;
};

class Bounded final : public Limited {
 public:
  Bounded(std::unique_ptr<Shape> child, std::vector<std::unique_ptr<Shape>> bounds)
      : Limited(std::move(child), std::move(bounds)) {}

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;

 protected:
  bool contains(const Vec3& p) const override { return child_->inside(p); }

 private:
  bool reaches(const Ray& ray, double tmin, double tmax) const;
};

}  // namespace strale::shapes
