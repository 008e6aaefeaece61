// Where rays leaving a surface start.
#pragma once

#include <algorithm>
#include <cmath>

#include "math/vec.h"
#include "shapes/shape.h"

namespace strale::render {

// Start distance for rays leaving a surface point: relative to the point's magnitude, so that
// spawned rays never find the surface they leave.
inline double spawn_epsilon(const math::Vec3& p) {
  double m = std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z)));
  return shapes::kMinT * std::max(1.0, m * 1e-3);
}

}  // namespace strale::render
