// What a leaf shape's surface looks like: its compiled pigment and finish.
#pragma once

#include <memory>

#include "scene/description.h"
#include "shading/pigment.h"

namespace strale::shading {

struct Material {
  std::shared_ptr<const Pigment> pigment;
  scene::Finish finish;
  double ior = 1.0;  // from the interior, for fresnel reflection and refraction
  bool has_interior = false;
};

}  // namespace strale::shading
