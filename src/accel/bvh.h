// Bounding volume hierarchy over finite shapes, built with the binned surface-area heuristic and
// flattened depth-first (left child follows its parent). Unbounded shapes stay outside it and are
// tested beside it by the Scene accelerator.
#pragma once

#include <cstdint>
#include <vector>

#include "math/bbox.h"
#include "shapes/shape.h"

namespace strale::accel {

using math::BBox;
using math::Ray;
using math::Vec3;
using shapes::Hit;
using shapes::Shape;
using shapes::TestCounters;

// Precomputed per-ray data for the slab tests.
struct RayInfo {
  Ray ray;
  Vec3 inv_dir;
  int neg[3];
  explicit RayInfo(const Ray& r);
};

class Bvh {
 public:
  Bvh() = default;
  explicit Bvh(std::vector<const Shape*> shapes, int max_leaf = 2);

  // Nearest hit in (tmin, tmax).
  bool intersect(const RayInfo& ri, double tmin, double tmax, Hit& hit,
                 TestCounters* counters) const;
  // Any hit in (tmin, tmax) accepted by filter(hit, top_level_shape) (for shadow rays); the filter
  // may also record transparent occluders. Returns true as soon as the filter says "opaque".
  template <class Filter>
  bool occluded(const RayInfo& ri, double tmin, double tmax, Filter&& filter,
                TestCounters* counters) const;

  size_t node_count() const { return nodes_.size(); }
  int depth() const { return depth_; }
  bool empty() const { return shapes_.empty(); }
  BBox bounds() const { return nodes_.empty() ? BBox{} : nodes_[0].box; }

 private:
  struct Node {
    BBox box;
    uint32_t first = 0;  // leaf: first shape index; inner: index of the right child
    uint16_t count = 0;  // shapes in a leaf; 0 for inner nodes
    uint8_t axis = 0;    // split axis of an inner node
  };
  struct Ref {
    BBox box;
    Vec3 centroid;
    const Shape* shape;
  };
  int build(std::vector<Ref>& refs, size_t begin, size_t end, int depth);
  static bool box_hit(const BBox& b, const RayInfo& ri, double tmin, double tmax);

  std::vector<Node> nodes_;
  std::vector<const Shape*> shapes_;
  int max_leaf_ = 2;
  int depth_ = 0;
};

inline bool Bvh::box_hit(const BBox& b, const RayInfo& ri, double tmin, double tmax) {
  const Vec3& o = ri.ray.origin;
  double tx0 = ((ri.neg[0] ? b.hi.x : b.lo.x) - o.x) * ri.inv_dir.x;
  double tx1 = ((ri.neg[0] ? b.lo.x : b.hi.x) - o.x) * ri.inv_dir.x;
  double ty0 = ((ri.neg[1] ? b.hi.y : b.lo.y) - o.y) * ri.inv_dir.y;
  double ty1 = ((ri.neg[1] ? b.lo.y : b.hi.y) - o.y) * ri.inv_dir.y;
  double tz0 = ((ri.neg[2] ? b.hi.z : b.lo.z) - o.z) * ri.inv_dir.z;
  double tz1 = ((ri.neg[2] ? b.lo.z : b.hi.z) - o.z) * ri.inv_dir.z;
  // NaN (0 * inf on a slab boundary) must not reject: max/min below ignore it on the right side.
  double t0 = std::max(std::max(tx0, ty0), std::max(tz0, tmin));
  double t1 = std::min(std::min(tx1, ty1), std::min(tz1, tmax));
  return t0 <= t1;
}

template <class Filter>
bool Bvh::occluded(const RayInfo& ri, double tmin, double tmax, Filter&& filter,
                   TestCounters* counters) const {
  if (nodes_.empty()) return false;
  uint32_t stack[128];
  int sp = 0;
  uint32_t idx = 0;
  Hit h;
  for (;;) {
    const Node& n = nodes_[idx];
    if (counters) ++counters->bbox_tests;
    if (box_hit(n.box, ri, tmin, tmax)) {
      if (n.count > 0) {
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          const Shape* s = shapes_[i];
          if (counters) ++counters->tests[int(s->kind())];
          if (s->intersect(ri.ray, tmin, tmax, h)) {
            if (counters) ++counters->hits[int(s->kind())];
            if (filter(h, s)) return true;
          }
        }
      } else {
        // Near child first so opaque occluders are found early.
        uint32_t near = idx + 1, far = n.first;
        if (ri.neg[n.axis]) std::swap(near, far);
        stack[sp++] = far;
        idx = near;
        continue;
      }
    }
    if (sp == 0) break;
    idx = stack[--sp];
  }
  return false;
}

}  // namespace strale::accel
