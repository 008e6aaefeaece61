#include "shading/tiling_patterns.h"

#include <algorithm>
#include <cmath>

namespace strale::shading {

bool tiling_is_drawn(int type) {
  return type == 1;
}

double tiling_value(const scene::PatternParams& q, const math::Vec3& p) {
  if (q.tiling_type != 1) return 0.5;
  const double dx = std::fabs(p.x - std::round(p.x)), dz = std::fabs(p.z - std::round(p.z));
  return 1 - 2 * std::min(dx, dz);
}

}  // namespace strale::shading
