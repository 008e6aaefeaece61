// A ray Q = origin + t * direction, the notes' S + tD.
#pragma once

#include "math/vec.h"

namespace strale::math {

struct Ray {
  Vec3 origin;
  Vec3 direction;
  Vec3 at(double t) const { return origin + direction * t; }
};

}  // namespace strale::math
