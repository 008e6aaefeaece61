#include "accel/bvh.h"

#include <algorithm>
#include <cmath>

namespace strale::accel {

RayInfo::RayInfo(const Ray& r) : ray(r) {
  for (int a = 0; a < 3; ++a) {
    double d = r.direction[a];
    inv_dir[a] = 1.0 / d;  // +-inf for 0: the slab test handles it
    neg[a] = std::signbit(d) ? 1 : 0;
  }
}

Bvh::Bvh(std::vector<const Shape*> shapes, int max_leaf) : max_leaf_(std::max(1, max_leaf)) {
  std::vector<Ref> refs;
  refs.reserve(shapes.size());
  for (const Shape* s : shapes) {
    BBox b = s->bounds();
    if (b.empty()) continue;  // a shape with no extent can never be hit
    refs.push_back({b, b.center(), s});
  }
  if (refs.empty()) return;
  nodes_.reserve(refs.size() * 2);
  build(refs, 0, refs.size(), 1);
  shapes_.reserve(refs.size());
  for (const Ref& r : refs) shapes_.push_back(r.shape);
}

int Bvh::build(std::vector<Ref>& refs, size_t begin, size_t end, int depth) {
  depth_ = std::max(depth_, depth);
  int index = int(nodes_.size());
  nodes_.push_back({});
  BBox box, cbox;
  for (size_t i = begin; i < end; ++i) {
    box.extend(refs[i].box);
    cbox.extend(refs[i].centroid);
  }
  nodes_[index].box = box;
  size_t n = end - begin;
  auto make_leaf = [&] {
    nodes_[index].first = uint32_t(begin);
    nodes_[index].count = uint16_t(n);
  };
  if (n <= size_t(max_leaf_)) {
    make_leaf();
    return index;
  }
  if (depth >= 48) {
    // Pathological input (many coincident boxes): median splits from here on, which halve the
    // count each level, so the traversal stack (128) is never exceeded.
    int axis = max_axis(box.size());
    std::nth_element(
        refs.begin() + begin, refs.begin() + begin + n / 2, refs.begin() + end,
        [&](const Ref& a, const Ref& b) { return a.centroid[axis] < b.centroid[axis]; });
    size_t mid = begin + n / 2;
    nodes_[index].axis = uint8_t(axis);
    build(refs, begin, mid, depth + 1);
    uint32_t right = uint32_t(build(refs, mid, end, depth + 1));
    nodes_[index].first = right;
    nodes_[index].count = 0;
    return index;
  }
  // Binned SAH along the centroid box's widest axis.
  constexpr int kBins = 16;
  int axis = max_axis(cbox.size());
  double lo = cbox.lo[axis], extent = cbox.hi[axis] - lo;
  size_t mid;
  if (!(extent > 0)) {
    mid = begin + n / 2;  // all centroids coincide: split evenly
  } else {
    struct Bin {
      BBox box;
      size_t count = 0;
    } bins[kBins];
    auto bin_of = [&](const Ref& r) {
      int b = int((r.centroid[axis] - lo) / extent * kBins);
      return std::clamp(b, 0, kBins - 1);
    };
    for (size_t i = begin; i < end; ++i) {
      Bin& b = bins[bin_of(refs[i])];
      b.box.extend(refs[i].box);
      ++b.count;
    }
    double right_area[kBins];
    size_t right_count[kBins];
    BBox acc;
    size_t cnt = 0;
    for (int i = kBins - 1; i > 0; --i) {
      acc.extend(bins[i].box);
      cnt += bins[i].count;
      right_area[i] = acc.surface_area();
      right_count[i] = cnt;
    }
    double best_cost = INFINITY;
    int best_split = -1;
    acc = BBox{};
    cnt = 0;
    for (int i = 0; i < kBins - 1; ++i) {
      acc.extend(bins[i].box);
      cnt += bins[i].count;
      if (cnt == 0 || right_count[i + 1] == 0) continue;
      double cost =
          acc.surface_area() * double(cnt) + right_area[i + 1] * double(right_count[i + 1]);
      if (cost < best_cost) {
        best_cost = cost;
        best_split = i;
      }
    }
    double leaf_cost = box.surface_area() * double(n);
    if (best_split < 0) {
      mid = begin + n / 2;
    } else if (n <= 8 && best_cost >= leaf_cost) {
      make_leaf();
      return index;
    } else {
      auto it = std::partition(refs.begin() + begin, refs.begin() + end,
                               [&](const Ref& r) { return bin_of(r) <= best_split; });
      mid = size_t(it - refs.begin());
    }
  }
  if (mid == begin || mid == end) {
    std::nth_element(
        refs.begin() + begin, refs.begin() + begin + n / 2, refs.begin() + end,
        [&](const Ref& a, const Ref& b) { return a.centroid[axis] < b.centroid[axis]; });
    mid = begin + n / 2;
  }
  nodes_[index].axis = uint8_t(axis);
  build(refs, begin, mid, depth + 1);
  uint32_t right = uint32_t(build(refs, mid, end, depth + 1));
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

bool Bvh::intersect(const RayInfo& ri, double tmin, double tmax, Hit& hit,
                    TestCounters* counters) const {
  if (nodes_.empty()) return false;
  uint32_t stack[128];
  int sp = 0;
  uint32_t idx = 0;
  bool found = false;
  for (;;) {
    const Node& n = nodes_[idx];
    if (counters) ++counters->bbox_tests;
    if (box_hit(n.box, ri, tmin, tmax)) {
      if (n.count > 0) {
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          const Shape* s = shapes_[i];
          if (counters) ++counters->tests[int(s->kind())];
          if (s->intersect(ri.ray, tmin, tmax, hit)) {
            if (counters) ++counters->hits[int(s->kind())];
            tmax = hit.t;
            found = true;
          }
        }
      } else {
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
  return found;
}

}  // namespace strale::accel
