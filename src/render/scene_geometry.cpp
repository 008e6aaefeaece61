#include "render/scene_geometry.h"

#include <algorithm>
#include <cmath>

#include "render/spawn.h"
#include "shading/lighting.h"

namespace strale::render {

using math::Ray;
using shapes::Hit;
using shapes::Shape;

SceneGeometry::SceneGeometry(std::vector<std::unique_ptr<Shape>> roots,
                             std::vector<std::unique_ptr<Primitive>> primitives)
    : roots_(std::move(roots)), primitives_(std::move(primitives)) {
  std::vector<const Shape*> finite;
  std::vector<uint32_t> rank;
  std::vector<math::BBox> boxes;
  for (const auto& s : roots_) {
    math::BBox b = s->bounds();
    const uint32_t r = uint32_t(finite.size() + unbounded_.size());
    if (b.is_finite()) {
      finite.push_back(s.get());
      rank.push_back(r);
      boxes.push_back(b);
    } else {
      unbounded_.push_back(s.get());
      unbounded_rank_.push_back(r);
    }
  }
  bvh_ = accel::Bvh(boxes);
  for (uint32_t k : bvh_.order()) {
    finite_.push_back(finite[k]);
    finite_rank_.push_back(rank[k]);
  }
}

bool SceneGeometry::shows(const Primitive& p, RayMask mask) {
  switch (mask) {
    case RayMask::None:
      return true;
    case RayMask::Camera:
      return !p.no_image;
    case RayMask::Reflected:
      return !p.no_reflection;
    case RayMask::Shadow:
      return !p.no_shadow;
    case RayMask::Radiosity:
      return !p.no_radiosity;
  }
  return true;
}

bool SceneGeometry::visible(const Hit& h, RayMask mask) const {
  return shows(primitive(h), mask);
}

bool SceneGeometry::intersect(const Ray& ray, double tmin, double tmax, Hit& hit, RayMask mask,
                              shapes::TestCounters* counters) const {
  // Coincident surfaces (a board's squares flush with the board): within this relative slack
  // two hits are one distance, and the object written first is seen, whatever the order the
  // hierarchy asks them in (measured: advanced/pawns.pov shows its rosewood squares, written
  // before the pine board whose top they share).
  auto slack = [](double t) { return 1e-10 * std::max(1.0, std::fabs(t)); };
  bool found = false;
  uint32_t best_rank = 0;
  auto test = [&](const Shape* s, uint32_t rank, double lo, double& hi, Hit& out) {
    if (hidden(*s, mask)) return false;
    if (counters) ++counters->tests[int(s->kind())];
    Hit h;
    if (!s->intersect(ray, lo, hi, h)) return false;
    if (counters) ++counters->hits[int(s->kind())];
    if (found && h.t >= out.t - slack(out.t) && rank > best_rank) return false;
    out = h;
    best_rank = rank;
    found = true;
    hi = h.t + slack(h.t);
    return true;
  };
  // A surface the mask hides is passed by asking again beyond it; rare, so done by re-querying.
  double lo = tmin;
  for (int guard = 0; guard < 64; ++guard) {
    double hi = tmax;
    found = false;
    for (size_t i = 0; i < unbounded_.size(); ++i)
      test(unbounded_[i], unbounded_rank_[i], lo, hi, hit);
    accel::RayInfo ri(ray);
    long long* boxes = counters ? &counters->bbox_tests : nullptr;
    bvh_.nearest(
        ri, lo, hi,
        [&](uint32_t slot, double& h) {
          return test(finite_[slot], finite_rank_[slot], lo, h, hit);
        },
        boxes);
    if (!found || visible(hit, mask)) return found;
    lo = hit.t;
  }
  return false;
}

shading::Rgb SceneGeometry::transmittance(const Ray& ray, double tmin, double tmax,
                                          shapes::TestCounters* counters) const {
  shading::Rgb f{1, 1, 1};
  Hit h;
  double lo = tmin;
  // Each surface in order along the segment filters what passes (a bounded walk: a ray through
  // thousands of panes keeps only what is still visible).
  for (int guard = 0; guard < 1024; ++guard) {
    if (!intersect(ray, lo, tmax, h, RayMask::Shadow, counters)) break;
    math::Vec3 at = ray.at(h.t);
    lo = h.t + spawn_epsilon(at);
    const shading::Material& m = primitive(h).material_of(h.part);
    if (m.opaque) return {};
    f = f * see_through(m, h, at);
    if (f.max() <= 0) return {};
  }
  return f;
}

bool SceneGeometry::inside(const math::Vec3& p, bool solid_only) const {
  for (const auto& r : roots_) {
    if (solid_only && primitives_[r->tag]->hollow) continue;
    if (r->inside(p)) return true;
  }
  return false;
}

std::vector<const Primitive*> SceneGeometry::enclosing(const math::Vec3& p) const {
  std::vector<const Primitive*> out;
  for (const auto& r : roots_)
    if (r->bounds().contains(p) && r->inside(p)) out.push_back(primitives_[r->tag].get());
  return out;
}

}  // namespace strale::render
