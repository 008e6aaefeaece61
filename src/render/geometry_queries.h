// trace() and inside() for the scene language: each object asked about is built once into the
// tracer's shapes and kept for later questions about the same object.
#pragma once

#include <memory>

#include "scene/queries.h"

namespace strale::render {

// A fresh implementation; give it to sdl::ParseOptions::geometry (scene/queries.h).
std::shared_ptr<scene::GeometryQueries> make_geometry_queries();

}  // namespace strale::render
