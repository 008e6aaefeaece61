// NURBS surface to a plain triangle list, for renderers: positions, unit normals and uv.
//
// Meant use (a scene's NURBS object): build a NurbsSurface from the scene's control points,
// weights, knots and degrees; turn each trimming curve into a TrimLoop (trim_loop_from_curve,
// or the polygon itself); call tessellate_surface once at parse time, and hand the mesh to the
// triangle-mesh shape with per-vertex normals (smooth shading) and uv (uv_mapping).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/curves/nurbs_curve.h"
#include "geometry/curves/nurbs_surface.h"
#include "geometry/curves/trim_region.h"

namespace strale::curves {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // unit surface normals (du x dv) at the vertices
  std::vector<Vec2> uvs;      // surface parameters mapped to [0, 1] over the domain
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise around the normal
};

struct MeshOptions {
  // Largest allowed distance between a flat triangle and the surface, in object units
  // (bounded from each Bezier patch's second differences and twist, GLU's object-space
  // parametric error; for rational patches the bound is scaled by the weights' spread).
  double tolerance = 1e-3;
  int min_steps = 2;   // per knot span and direction
  int max_steps = 64;  // per knot span and direction
};

// Tessellates the surface, keeping only the region inside the trimming loops (given in the
// surface's own parameters; counter-clockwise outer loops, clockwise holes; none = whole).
// Throws CurveError for an invalid surface or options.
TriangleMesh tessellate_surface(const NurbsSurface& surface,
                                const std::vector<TrimLoop>& trims = {},
                                const MeshOptions& options = {});

// A closed trimming curve in the parameter plane (x, y of the curve = u, v) as a polyline,
// `steps_per_span` samples per knot span.
TrimLoop trim_loop_from_curve(const NurbsCurve& curve, int steps_per_span = 16);

}  // namespace strale::curves
