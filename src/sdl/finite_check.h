// Which part of a finished object holds a value that is not a finite number (nan from 0/0, inf
// from 1/0 or an overflow): POV-Ray leaves such shapes out with a warning, and so does Strale,
// rather than letting a sphere at a nan centre fill the whole image.
#pragma once

#include <optional>
#include <string>

#include "scene/description.h"

namespace strale::sdl {

// "its transform", "its centre", ... for the first non-finite field found; nothing if all are
// finite. Only the object's own data: the children of a CSG were checked when they were made.
std::optional<std::string> non_finite_part(const scene::Object& o);

}  // namespace strale::sdl
