// POV-Ray's bicubic_patch: a bicubic Bezier patch over a 4 x 4 net, drawn as POV-Ray draws it,
// as flat triangles over its subdivision: 2^u_steps by 2^v_steps subpatches at most, fewer
// where a subpatch is already within `flatness` of flat (flatness 0: always the full
// subdivision). The triangles carry the patch's own normals and its (u, v) for uv mapping.
#pragma once

#include <array>

#include "math/matrix.h"
#include "shapes/mesh.h"

namespace strale::shapes {

// The net, row by row: points[4 * i + j], j along u, i along v.
using PatchNet = std::array<Vec3, 16>;

// The patch point at (u, v) in [0, 1]^2 and its partial derivatives.
Vec3 patch_point(const PatchNet& net, double u, double v, Vec3* du = nullptr, Vec3* dv = nullptr);
// The unit normal du x dv at (u, v); a degenerate corner (a collapsed edge) takes the normal a
// little inside the patch.
Vec3 patch_normal(const PatchNet& net, double u, double v);

// The triangles of the subdivision, in world space (`to_world` applied to the net's points).
MeshInput bicubic_patch_mesh(const PatchNet& net, int u_steps, int v_steps, double flatness,
                             const math::Transform& to_world);

}  // namespace strale::shapes
