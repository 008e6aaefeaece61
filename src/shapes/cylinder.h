// POV-Ray's cylinder: a cone frustum with equal radii (see cone.h).
#pragma once

#include <memory>

#include "shapes/cone.h"

namespace strale::shapes {

inline std::unique_ptr<Cone> make_cylinder(const Vec3& base, const Vec3& cap, double radius,
                                           bool open) {
  return std::make_unique<Cone>(base, radius, cap, radius, open);
}

}  // namespace strale::shapes
