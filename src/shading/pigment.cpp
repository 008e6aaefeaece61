#include "shading/pigment.h"

#include <cmath>

namespace strale::shading {

int checker_value(const Vec3& p) {
  constexpr double kTolerance = 1e-9;
  long long s = (long long)std::floor(p.x + kTolerance) + (long long)std::floor(p.y + kTolerance) +
                (long long)std::floor(p.z + kTolerance);
  return int(s & 1);
}

Pigment::Pigment(const scene::Pigment* source, const math::Transform& to_world) {
  if (!source) {
    to_world_ = to_world;
    identity_ = to_world_.is_identity();
    return;  // POV-Ray's default pigment: black
  }
  kind_ = source->pattern;
  color_ = source->color;
  to_world_ = source->transform.then(to_world);
  identity_ = to_world_.is_identity();
  if (kind_ == scene::PatternKind::Checker) {
    // POV-Ray's default checker colours are blue and green.
    static const scene::Pigment kBlue{scene::PatternKind::Solid, {0, 0, 1}, {}, {}, {}};
    static const scene::Pigment kGreen{scene::PatternKind::Solid, {0, 1, 0}, {}, {}, {}};
    for (int i = 0; i < 2; ++i) {
      const scene::Pigment* e =
          i < int(source->entries.size()) ? source->entries[i].get() : (i == 0 ? &kBlue : &kGreen);
      entries_.push_back(std::make_unique<Pigment>(e, to_world_));
    }
  }
}

bool Pigment::may_be_transparent() const {
  if (kind_ == scene::PatternKind::Solid) return color_.f > 0 || color_.t > 0;
  for (const auto& e : entries_)
    if (e->may_be_transparent()) return true;
  return false;
}

scene::Color Pigment::evaluate(const Vec3& world) const {
  if (kind_ == scene::PatternKind::Solid) return color_;
  return eval_pattern(world);
}

scene::Color Pigment::eval_pattern(const Vec3& world) const {
  Vec3 p = identity_ ? world : to_world_.inverse_point(world);
  switch (kind_) {
    case scene::PatternKind::Checker:
      return entries_[checker_value(p)]->evaluate(world);
    default:  // Solid, and patterns not drawn yet (the creation step warns about those)
      break;
  }
  return color_;
}

}  // namespace strale::shading
