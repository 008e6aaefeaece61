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

// The same for a light ("location", "colour", ...) and a camera: a nan there spoils every pixel.
std::optional<std::string> non_finite_part(const scene::Light& l);
std::optional<std::string> non_finite_part(const scene::Camera& c);

// Where an isosurface's function is not a finite number, sampled on a 5 x 5 x 5 grid over its
// container: "gives nan at <0, 0, 0>"; nothing if every sample is finite or the function calls
// pattern or pigment functions (those are only known to the renderer). A warning, not a reason
// to drop the shape: POV-Ray draws the rest.
std::optional<std::string> isosurface_non_finite(const scene::Isosurface& iso);

}  // namespace strale::sdl
