// Limit positions, normals and tangents of subdivision surfaces; triangle lists for renderers.
#pragma once

#include <array>
#include <vector>

#include "geometry/mesh/subdivide.h"

namespace strale::mesh {

struct LimitSurface {
  std::vector<Vec3> positions;  // where each vertex converges to under infinite subdivision
  std::vector<Vec3> normals;    // unit limit normals (outward for counter-clockwise faces)
  // Unit limit tangents, perpendicular to the normals: toward the vertex's first edge (its
  // boundary edge on a boundary), along the crease on a crease. cross(normal, tangent) is
  // the second tangent of the frame.
  std::vector<Vec3> tangents;
};

// Limit position, normal and tangent of every vertex. The rule of each vertex is that of its
// current sharpness (boundaries are infinitely sharp); a crease's normal is that of the side
// counter-clockwise from its first sharp edge, a corner's the area-weighted normal of its
// ring. For Catmull-Clark on a mesh that is not all quads the masks are applied after one
// step, whose vertex points keep the parent's indices. Loop needs a triangle mesh (throws
// MeshError otherwise).
LimitSurface limit_surface(const Mesh& mesh, const SubdivisionOptions& options);

// Moves every vertex to its limit position (topology unchanged).
void move_to_limit(Mesh& mesh, const SubdivisionOptions& options);

// A plain indexed triangle list, the form a renderer draws.
struct TriangleList {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // one per position
  std::vector<std::array<Index, 3>> triangles;
};

// Fan-triangulates every face of `mesh`; `normals` must have one entry per vertex.
TriangleList triangle_list(const Mesh& mesh, const std::vector<Vec3>& normals);

// What a subdivision-surface object renders: `levels` uniform steps of the control mesh, then
// every vertex on the limit surface with its limit normal (to_limit), or kept where the last
// step put it with the limit normals still used for shading.
TriangleList subdivision_surface(const Mesh& control, const SubdivisionOptions& options, int levels,
                                 bool to_limit = true);

// Uniform levels after which the longest control edge, halved per level, is at most
// `max_edge_length` (for choosing levels from a projected size); clamped to 0..max_levels.
int levels_for_edge_length(const Mesh& control, double max_edge_length, int max_levels = 6);

}  // namespace strale::mesh
