// Bounding volume hierarchy over boxes: built with the binned surface-area heuristic and flattened
// depth-first (a left child follows its parent). It knows nothing of what the boxes hold: a leaf
// names items by their index in the builder's input, and the caller's callback tests them. The
// scene's top level (render/scene_geometry.h) and every triangle mesh (shapes/mesh.h) use it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "math/bbox.h"
#include "math/ray.h"

namespace strale::accel {

using math::BBox;
using math::Ray;
using math::Vec3;

// Per-ray data for the slab tests.
struct RayInfo {
  Ray ray;
  Vec3 inv_dir;
  int neg[3];
  explicit RayInfo(const Ray& r);
  // Entry distance into b within (tmin, tmax), or +inf when missed.
  double enter(const BBox& b, double tmin, double tmax) const;
};

class Bvh {
 public:
  Bvh() = default;
  // Items with an empty box are left out (they can never be hit). Leaves hold at most
  // `max_leaf` items, except for pathological input (many coincident boxes).
  explicit Bvh(std::span<const BBox> boxes, int max_leaf = 2);

  bool empty() const { return nodes_.empty(); }
  size_t node_count() const { return nodes_.size(); }
  int depth() const { return depth_; }
  BBox bounds() const { return nodes_.empty() ? BBox{} : nodes_[0].box; }
  // The items in leaf order: slot k of a leaf range holds item order()[k].
  const std::vector<uint32_t>& order() const { return order_; }

  // Nearest-first walk: calls leaf(slot, tmax) for each leaf slot whose box the ray enters
  // before tmax; leaf returns true when it found a hit and lowered tmax, which prunes the rest.
  // `box_tests` counts the boxes tested (statistics). Returns whether any leaf returned true.
  template <class Leaf>
  bool nearest(const RayInfo& ri, double tmin, double& tmax, Leaf&& leaf,
               long long* box_tests = nullptr) const;
  // Any-hit walk: calls visit(slot) for slots whose boxes the ray meets in (tmin, tmax), nearest
  // boxes first, until visit returns true (then returns true).
  template <class Visit>
  bool any(const RayInfo& ri, double tmin, double tmax, Visit&& visit,
           long long* box_tests = nullptr) const;

 private:
  struct Node {
    BBox box;
    uint32_t first = 0;  // leaf: first slot; inner: index of the right child
    uint32_t count = 0;  // slots in a leaf; 0 for inner nodes
  };
  struct Ref;
  uint32_t build(std::vector<Ref>& refs, uint32_t begin, uint32_t end, int depth);

  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
  int max_leaf_ = 2;
  int depth_ = 0;
  static constexpr int kStack = 128;  // the builder keeps the depth below this
};

template <class Leaf>
bool Bvh::nearest(const RayInfo& ri, double tmin, double& tmax, Leaf&& leaf,
                  long long* box_tests) const {
  if (nodes_.empty()) return false;
  if (box_tests) ++*box_tests;
  if (ri.enter(nodes_[0].box, tmin, tmax) == BBox::kInf) return false;
  uint32_t stack[kStack];
  double stack_t[kStack];
  int sp = 0;
  uint32_t idx = 0;
  bool found = false;
  for (;;) {
    const Node& node = nodes_[idx];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        if (leaf(i, tmax)) found = true;
        if (tmax < tmin) return found;  // the leaf closed the interval: nothing more to find
      }
    } else {
      uint32_t l = idx + 1, r = node.first;
      double tl = ri.enter(nodes_[l].box, tmin, tmax);
      double tr = ri.enter(nodes_[r].box, tmin, tmax);
      if (box_tests) *box_tests += 2;
      if (tl != BBox::kInf && tr != BBox::kInf) {
        if (tr < tl) std::swap(l, r), std::swap(tl, tr);
        stack[sp] = r;  // the farther child waits
        stack_t[sp++] = tr;
        idx = l;
        continue;
      }
      if (tl != BBox::kInf || tr != BBox::kInf) {
        idx = tl != BBox::kInf ? l : r;
        continue;
      }
    }
    // Pop, skipping nodes entered beyond the (possibly lowered) tmax.
    for (;;) {
      if (sp == 0) return found;
      --sp;
      if (stack_t[sp] <= tmax) break;
    }
    idx = stack[sp];
  }
}

template <class Visit>
bool Bvh::any(const RayInfo& ri, double tmin, double tmax, Visit&& visit,
              long long* box_tests) const {
  // The nearest-first walk finds an occluder soonest; the first one closes the interval.
  return nearest(
      ri, tmin, tmax,
      [&](uint32_t slot, double& hi) {
        if (!visit(slot)) return false;
        hi = -BBox::kInf;
        return true;
      },
      box_tests);
}

}  // namespace strale::accel
