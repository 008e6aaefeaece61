// Wrinkles' field: a stand-in, since POV-Ray's wrinkles are not built on its DNoise
// (measured, docs/textures.md) and their own field is not recovered yet. Built on
// functions/internal/noise.h; its values are Strale's own, calibrated to povray's spread of
// slopes (bumps and dents use POV-Ray's DNoise itself, normal_patterns.cpp).
#pragma once

#include "math/vec.h"

namespace strale::shading {

// A smooth vector field with components in [-1, 1]: three independent signed_noise fields (the
// points are far apart), each 0 on the integer lattice of its own shifted copy.
math::Vec3 vector_noise(const math::Vec3& p, int generator);

}  // namespace strale::shading
