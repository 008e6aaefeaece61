// Triangulation of a trimmed parameter domain: the region inside closed trimming loops
// (winding number > 0, so outer loops run counter-clockwise and holes clockwise, as GLU
// wants), cut along the sampling grid so every triangle lies in one grid cell.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec2;

using TrimLoop = std::vector<Vec2>;  // closed polyline; the last point may repeat the first
using UvTriangle = std::array<Vec2, 3>;

// Signed area (positive counter-clockwise).
double loop_area(const TrimLoop& loop);

// Triangles (counter-clockwise in uv) covering exactly the trimmed region, clipped to the grid
// spanned by the sorted lines `us` and `vs` (whose ends are the domain). No loops means the
// whole domain; loops that are all clockwise cut holes into the whole domain.
// Works cell by cell: vertical slabs at the loop vertices inside the cell and where loop edges
// cross its bottom and top; inside a slab the edge pieces are straight and ordered, so the
// region is a stack of trapezoids. Cells the loops do not touch become two triangles.
std::vector<UvTriangle> triangulate_trimmed(const std::vector<TrimLoop>& loops,
                                            std::span<const double> us, std::span<const double> vs);

}  // namespace strale::curves
