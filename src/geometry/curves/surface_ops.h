// Bezier decomposition of NURBS surfaces (the patches the tessellators sample).
#pragma once

#include <vector>

#include "geometry/curves/nurbs_surface.h"

namespace strale::curves {

struct BezierPatch {
  std::vector<Vec4> net;  // (degree_u+1) x (degree_v+1), row i along u: net[i*(degree_v+1)+j]
  double u0, u1, v0, v1;
};

// Patches in order: u segment major, v segment minor (patch r * segments_v + s).
struct BezierPatches {
  int degree_u = 0, degree_v = 0;
  int segments_u = 0, segments_v = 0;
  std::vector<BezierPatch> patches;
};

BezierPatches to_bezier_patches(const NurbsSurface& s);

}  // namespace strale::curves
