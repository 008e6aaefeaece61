// Pattern and pigment functions for the scene language (function { pattern { } } and
// function { pigment { } }), evaluated with the same pattern code the renderer draws with.
#pragma once

#include <memory>

#include "scene/queries.h"

namespace strale::render {

// A fresh implementation; give it to sdl::ParseOptions::pigments.
std::shared_ptr<scene::PigmentQueries> make_pigment_queries();

}  // namespace strale::render
