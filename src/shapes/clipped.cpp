#include "shapes/clipped.h"

namespace strale::shapes {

namespace {
// The box common to a shape and every shape of a list (inverted ones bound nothing).
BBox common_bounds(const Shape& s, const std::vector<std::unique_ptr<Shape>>& list) {
  BBox b = s.bounds();
  for (const auto& c : list) {
    if (c->inverted) continue;
    BBox cb = c->bounds();
    b.lo = max(b.lo, cb.lo);
    b.hi = min(b.hi, cb.hi);
  }
  return b;
}
}  // namespace

Clipped::Clipped(std::unique_ptr<Shape> child, std::vector<std::unique_ptr<Shape>> clips)
    : Shape(child->kind()), child_(std::move(child)), clips_(std::move(clips)) {
  bounds_ = common_bounds(*child_, clips_);
}

bool Clipped::kept(const Vec3& p) const {
  for (const auto& c : clips_)
    if (!c->inside(p)) return false;
  return true;
}

bool Clipped::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  return nearest_kept(
      *child_, ray, tmin, tmax, [&](const Hit& h) { return kept(ray.at(h.t)); }, hit);
}

void Clipped::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  size_t first = out.size();
  child_->intersect_all(ray, tmin, out);
  size_t w = first;
  for (size_t k = first; k < out.size(); ++k)
    if (kept(ray.at(out[k].t))) out[w++] = out[k];
  out.resize(w);
}

Bounded::Bounded(std::unique_ptr<Shape> child, std::vector<std::unique_ptr<Shape>> bounds)
    : Shape(child->kind()), child_(std::move(child)), bounding_(std::move(bounds)) {
  bounds_ = common_bounds(*child_, bounding_);
}

bool Bounded::reaches(const Ray& ray, double tmin, double tmax) const {
  // POV-Ray tests the object only when the ray meets every bounding shape (or starts in it).
  for (const auto& b : bounding_) {
    Hit h;
    if (b->inside(ray.at(tmin)) || b->intersect(ray, tmin, tmax, h)) continue;
    return false;
  }
  return true;
}

bool Bounded::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  return reaches(ray, tmin, tmax) && child_->intersect(ray, tmin, tmax, hit);
}

void Bounded::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  if (reaches(ray, tmin, BBox::kInf)) child_->intersect_all(ray, tmin, out);
}

}  // namespace strale::shapes
