// The scene's geometry as every ray query sees it: the top-level shapes (finite ones in one BVH,
// unbounded ones beside it) and the primitives their leaves name. The tracer's camera,
// reflected and refracted rays, its shadow rays and the language's trace() and inside() all
// ask it; later media and photons will too.
//
// Thread-safety: immutable once built; every query is const and may run on any thread.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "accel/bvh.h"
#include "render/primitive.h"
#include "shapes/shape.h"

namespace strale::render {

// Which primitives a ray does not see: camera rays skip no_image ones, reflected rays
// no_reflection ones, shadow rays no_shadow ones, radiosity rays no_radiosity ones.
enum class RayMask { None, Camera, Reflected, Shadow, Radiosity };

class SceneGeometry {
 public:
  SceneGeometry() = default;
  // Takes the top-level shapes; `primitives` are what their leaves' tags index.
  SceneGeometry(std::vector<std::unique_ptr<shapes::Shape>> roots,
                std::vector<std::unique_ptr<Primitive>> primitives);

  const Primitive& primitive(const shapes::Hit& h) const { return *primitives_[h.shape->tag]; }
  const std::vector<std::unique_ptr<shapes::Shape>>& roots() const { return roots_; }
  size_t finite_count() const { return finite_.size(); }

  // Nearest hit in (tmin, tmax) on a primitive the mask lets the ray see.
  bool intersect(const math::Ray& ray, double tmin, double tmax, shapes::Hit& hit,
                 RayMask mask = RayMask::None, shapes::TestCounters* counters = nullptr) const;
  // Whether some hit in (tmin, tmax) passes `block(hit, root)` (root: the top-level shape hit):
  // shadow rays, with the filter deciding about transparent surfaces. no_shadow primitives are
  // skipped before the filter.
  template <class Block>
  bool occluded(const math::Ray& ray, double tmin, double tmax, Block&& block,
                shapes::TestCounters* counters = nullptr) const;
  // The fraction of light passing from ray.at(tmin) to ray.at(tmax): zero at an opaque
  // surface, else the product of every transparent surface's filter and transmit.
  shading::Rgb transmittance(const math::Ray& ray, double tmin, double tmax,
                             shapes::TestCounters* counters = nullptr) const;
  // Whether p is inside some top-level object (that is not hollow, when `solid_only`).
  bool inside(const math::Vec3& p, bool solid_only = false) const;
  // The top-level objects holding p, outermost first: the camera's media. Only objects whose
  // bounding box holds p count, as POV-Ray finds the camera's.
  std::vector<const Primitive*> enclosing(const math::Vec3& p) const;

 private:
  static bool shows(const Primitive& p, RayMask mask);
  bool visible(const shapes::Hit& h, RayMask mask) const;
  // Whether every surface of a top-level object is hidden from such rays: its flags pass down
  // to all its parts, so it need not be intersected at all.
  bool hidden(const shapes::Shape& root, RayMask mask) const {
    return !shows(*primitives_[root.tag], mask);
  }

  std::vector<std::unique_ptr<shapes::Shape>> roots_;
  std::vector<std::unique_ptr<Primitive>> primitives_;
  std::vector<const shapes::Shape*> finite_;  // in BVH slot order
  std::vector<const shapes::Shape*> unbounded_;
  // Each object's place in the scene (finite ones by BVH slot): of two surfaces met at the
  // same distance the one written first is seen.
  std::vector<uint32_t> finite_rank_, unbounded_rank_;
  accel::Bvh bvh_;
};

template <class Block>
bool SceneGeometry::occluded(const math::Ray& ray, double tmin, double tmax, Block&& block,
                             shapes::TestCounters* counters) const {
  shapes::Hit h;
  auto test = [&](const shapes::Shape* s) {
    if (hidden(*s, RayMask::Shadow)) return false;
    if (counters) ++counters->tests[int(s->kind())];
    if (!s->intersect_any(ray, tmin, tmax, h)) return false;
    if (counters) ++counters->hits[int(s->kind())];
    return visible(h, RayMask::Shadow) && block(h, *s);
  };
  for (const shapes::Shape* s : unbounded_)
    if (test(s)) return true;
  accel::RayInfo ri(ray);
  return bvh_.any(
      ri, tmin, tmax, [&](uint32_t slot) { return test(finite_[slot]); },
      counters ? &counters->bbox_tests : nullptr);
}

}  // namespace strale::render
