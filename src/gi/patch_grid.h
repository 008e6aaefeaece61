// Patches cut into elements with shared corners: a parallelogram into an nu x nv grid of
// quadrilaterals, a triangle into n^2 triangles, a convex polygon into its fan's triangles cut
// alike. Counts along a shared edge depend only on that edge, so neighbouring patches made with
// one element size meet corner to corner (no T-vertices) when their edges match.
#pragma once

#include "gi/model.h"

namespace strale::gi {

struct PatchMaterial {
  Rgb emission, reflectance;
  Index surface = 0;
  bool occludes = true;
};

// Elements along an edge of this length for the target element size (at least 1).
int divisions(double length, double element_size);

// origin + s * u + t * v for s, t in [0, 1]: front side along cross(u, v). Returns elements added.
int add_parallelogram(Model& model, const Vec3& origin, const Vec3& u, const Vec3& v, int nu,
                      int nv, const PatchMaterial& material);

// The triangle a, b, c (front by the right-hand rule) cut into n^2 triangles.
int add_triangle(Model& model, const Vec3& a, const Vec3& b, const Vec3& c, int n,
                 const PatchMaterial& material);

// A quadrilateral (planar, convex) a b c d as a bilinear grid nu x nv.
int add_quad(Model& model, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int nu,
             int nv, const PatchMaterial& material);

// Merges vertices of the model from `first_vertex` on that lie within `tolerance` of each
// other, so that patches of one surface side share corners (Gouraud values then average across
// patch edges). Corners of elements are renumbered; unused vertices stay.
void weld(Model& model, Index first_vertex, Index first_element, double tolerance);

}  // namespace strale::gi
