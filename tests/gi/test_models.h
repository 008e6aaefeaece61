// Small models the solver tests share.
#pragma once

#include "gi/patch_grid.h"

namespace strale::gi::test {

// The inside of the box [0, sx] x [0, sy] x [0, sz], normals inward, faces cut into elements of
// about `size`; every element has the given emission and reflectance.
inline Model closed_box(double sx, double sy, double sz, double size, const Rgb& emission,
                        const Rgb& reflectance) {
  Model m;
  auto face = [&](Vec3 o, Vec3 u, Vec3 v) {
    PatchMaterial mat{emission, reflectance, Index(m.surfaces.size()), true};
    m.surfaces.push_back({int(m.surfaces.size()) + 1, Side::Back, ""});
    add_parallelogram(m, o, u, v, divisions(length(u), size), divisions(length(v), size), mat);
  };
  const Vec3 X{sx, 0, 0}, Y{0, sy, 0}, Z{0, 0, sz};
  face({0, 0, 0}, X, Y);
  face(Z, Y, X);
  face({0, 0, 0}, Y, Z);
  face(X, Z, Y);
  face({0, 0, 0}, Z, X);
  face(Y, X, Z);
  return m;
}

}  // namespace strale::gi::test
