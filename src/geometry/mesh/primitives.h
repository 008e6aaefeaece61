// Primitive meshes, all centred at the origin with y up and outward (counter-clockwise) faces.
// Sizes follow Art of Illusion's defaults: each fits the cube [-0.5, 0.5]^3.
#pragma once

#include <string>

#include "geometry/mesh/mesh.h"

namespace strale::mesh {

Mesh make_cube();         // 6 quads, side 1
Mesh make_tetrahedron();  // circumradius 0.5
Mesh make_octahedron();
Mesh make_icosahedron();
// nu x nv quads in the plane y = 0 covering [-0.5, 0.5]^2 in x and z, facing +y.
Mesh make_grid(int nu, int nv);
// Radius 0.5, height 1 around the y axis; `segments` quads around, n-gon caps.
Mesh make_cylinder(int segments);
// Radius 0.5: quads, with triangle fans at the poles.
Mesh make_sphere(int segments, int rings);
// Major radius 0.375 and minor 0.125 around the y axis; nu x nv quads (closed, genus 1).
Mesh make_torus(int nu, int nv, double major = 0.375, double minor = 0.125);

// By name, for tools: cube, tetrahedron, octahedron, icosahedron, grid, cylinder, sphere,
// torus, with an optional resolution "grid:8x4", "torus:64x32", "cylinder:24". Throws
// std::invalid_argument for an unknown name; returns false from is_primitive_name.
bool is_primitive_name(const std::string& spec);
Mesh make_primitive(const std::string& spec);

}  // namespace strale::mesh
