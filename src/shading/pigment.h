// Pigments compiled for evaluation: a tree of patterns with world-to-pattern matrices baked in.
#pragma once

#include <memory>
#include <vector>

#include "math/matrix.h"
#include "scene/color.h"
#include "scene/description.h"

namespace strale::shading {

using math::Vec3;

// POV-Ray's checker pattern: 0 or 1 by the parity of the sum of the floored coordinates; the
// small offset keeps faces lying exactly on integer planes (such as y = 0) on one side.
int checker_value(const Vec3& p);

class Pigment {
 public:
  // `to_world`: the pattern space's parent (the object's texture space) to world.
  Pigment(const scene::Pigment* source, const math::Transform& to_world);

  // Colour with filter and transmit at a world point.
  scene::Color evaluate(const Vec3& world) const;
  // False when no point of the pigment has filter or transmit (shadow rays then need no colour).
  bool may_be_transparent() const;
  bool is_solid() const { return kind_ == scene::PatternKind::Solid; }
  const scene::Color& solid_color() const { return color_; }

 private:
  scene::Color eval_pattern(const Vec3& p) const;

  scene::PatternKind kind_ = scene::PatternKind::Solid;
  scene::Color color_{0, 0, 0};
  math::Transform to_world_;  // pattern space -> world
  bool identity_ = true;
  std::vector<std::unique_ptr<Pigment>> entries_;
};

}  // namespace strale::shading
