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

double RayInfo::enter(const BBox& b, double tmin, double tmax) const {
  const Vec3& o = ray.origin;
  double tx0 = ((neg[0] ? b.hi.x : b.lo.x) - o.x) * inv_dir.x;
  double tx1 = ((neg[0] ? b.lo.x : b.hi.x) - o.x) * inv_dir.x;
  double ty0 = ((neg[1] ? b.hi.y : b.lo.y) - o.y) * inv_dir.y;
  double ty1 = ((neg[1] ? b.lo.y : b.hi.y) - o.y) * inv_dir.y;
  double tz0 = ((neg[2] ? b.hi.z : b.lo.z) - o.z) * inv_dir.z;
  double tz1 = ((neg[2] ? b.lo.z : b.hi.z) - o.z) * inv_dir.z;
  // NaN (0 * inf on a slab plane) must not reject: std::max/min keep the other operand when
  // the NaN stands second, so the interval bounds go first.
  double t0 = std::max(std::max(tmin, tx0), std::max(ty0, tz0));
  double t1 = std::min(std::min(tmax, tx1), std::min(ty1, tz1));
  return t0 <= t1 ? t0 : BBox::kInf;
}

struct Bvh::Ref {
  BBox box;
  Vec3 centroid;
  uint32_t item;
};

namespace {
constexpr int kBins = 16;
constexpr int kMedianDepth = 48;  // from here on median splits, which halve the count per level
constexpr int kMaxDepth = 100;    // and past this, one big leaf (the traversal stack holds 128)
}  // namespace

Bvh::Bvh(std::span<const BBox> boxes, int max_leaf) : max_leaf_(std::max(1, max_leaf)) {
  std::vector<Ref> refs;
  refs.reserve(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i)
    if (!boxes[i].empty()) refs.push_back({boxes[i], boxes[i].center(), uint32_t(i)});
  if (refs.empty()) return;
  nodes_.reserve(refs.size() * 2 / size_t(max_leaf_) + 1);
  build(refs, 0, uint32_t(refs.size()), 1);
  order_.reserve(refs.size());
  for (const Ref& r : refs) order_.push_back(r.item);
}

uint32_t Bvh::build(std::vector<Ref>& refs, uint32_t begin, uint32_t end, int depth) {
  depth_ = std::max(depth_, depth);
  uint32_t index = uint32_t(nodes_.size());
  nodes_.push_back({});
  BBox box, cbox;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(refs[i].box);
    cbox.extend(refs[i].centroid);
  }
  nodes_[index].box = box;
  const uint32_t n = end - begin;
  if (n <= uint32_t(max_leaf_) || depth >= kMaxDepth) {
    nodes_[index].first = begin;
    nodes_[index].count = n;
    return index;
  }
  int axis = max_axis(cbox.size());
  double lo = cbox.lo[axis], extent = cbox.hi[axis] - lo;
  uint32_t mid = begin + n / 2;
  auto median = [&] {
    std::nth_element(
        refs.begin() + begin, refs.begin() + mid, refs.begin() + end,
        [&](const Ref& a, const Ref& b) { return a.centroid[axis] < b.centroid[axis]; });
  };
  if (depth >= kMedianDepth || !(extent > 0)) {
    median();
  } else {
    // Binned SAH along the centroid box's widest axis.
    BBox bin_box[kBins];
    uint32_t bin_count[kBins] = {};
    auto bin_of = [&](const Ref& r) {
      return std::clamp(int((r.centroid[axis] - lo) / extent * kBins), 0, kBins - 1);
    };
    for (uint32_t i = begin; i < end; ++i) {
      int b = bin_of(refs[i]);
      bin_box[b].extend(refs[i].box);
      ++bin_count[b];
    }
    double right_area[kBins];
    uint32_t right_count[kBins];
    BBox acc;
    uint32_t cnt = 0;
    for (int i = kBins - 1; i > 0; --i) {
      acc.extend(bin_box[i]);
      cnt += bin_count[i];
      right_area[i] = acc.surface_area();
      right_count[i] = cnt;
    }
    double best_cost = BBox::kInf;
    int best_split = -1;
    acc = BBox{};
    cnt = 0;
    for (int i = 0; i < kBins - 1; ++i) {
      acc.extend(bin_box[i]);
      cnt += bin_count[i];
      if (cnt == 0 || right_count[i + 1] == 0) continue;
      double cost = acc.surface_area() * cnt + right_area[i + 1] * right_count[i + 1];
      if (cost < best_cost) best_cost = cost, best_split = i;
    }
    if (best_split >= 0 && n <= 8 && best_cost >= box.surface_area() * n) {
      nodes_[index].first = begin;  // splitting does not pay
      nodes_[index].count = n;
      return index;
    }
    if (best_split >= 0) {
      auto it = std::partition(refs.begin() + begin, refs.begin() + end,
                               [&](const Ref& r) { return bin_of(r) <= best_split; });
      mid = uint32_t(it - refs.begin());
    }
    if (best_split < 0 || mid == begin || mid == end) {
      mid = begin + n / 2;
      median();
    }
  }
  build(refs, begin, mid, depth + 1);
  uint32_t right = build(refs, mid, end, depth + 1);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

}  // namespace strale::accel
