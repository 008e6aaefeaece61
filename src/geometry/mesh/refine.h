// Internal: the single refinement steps behind subdivide_once.
#pragma once

#include "geometry/mesh/subdivide.h"

namespace strale::mesh::detail {

Mesh catmull_clark_step(const Mesh& m, BoundaryRule br);
Mesh loop_step(const Mesh& m, BoundaryRule br);
// Child creases: both halves of a parent edge keep its decayed sharpness, vertices theirs.
void inherit_sharpness(const Mesh& m, Mesh& c, Index child_edges);

}  // namespace strale::mesh::detail
