// Catmull-Clark and Loop subdivision with boundaries and (semi-)sharp creases.
//
// The rules are those of DeRose, Kass and Truong, "Subdivision Surfaces in Character
// Animation" (SIGGRAPH 1998) for creases, Catmull and Clark (1978) and Loop (1987, his
// original beta) for smooth vertices, as OpenSubdiv applies them with uniform creasing:
// a crease of sharpness s uses the sharp rule while s >= 1, blends sharp and smooth by s
// in the step where it drops to 0, and each step lowers it by 1. Boundary edges are
// infinitely sharp; corners (boundary vertices with one face) optionally too.
#pragma once

#include "geometry/mesh/mesh.h"

namespace strale::mesh {

enum class Scheme { CatmullClark, Loop };

enum class BoundaryRule {
  EdgeOnly,       // boundary edges sharp, corners follow the crease rule
  EdgeAndCorner,  // boundary vertices with a single face stay fixed
};

struct SubdivisionOptions {
  Scheme scheme = Scheme::CatmullClark;
  BoundaryRule boundary = BoundaryRule::EdgeAndCorner;
};

// One uniform step. Child vertices are numbered: the parent's vertices first (same
// indices), then one per parent edge (num_vertices() + edge), then for Catmull-Clark one
// per parent face. Catmull-Clark makes one quad per face corner (child face h belongs to
// corner h); Loop makes four triangles per triangle (three corners, then the middle).
// Loop throws MeshError on faces that are not triangles.
Mesh subdivide_once(const Mesh& mesh, const SubdivisionOptions& options);
Mesh subdivide(const Mesh& mesh, const SubdivisionOptions& options, int levels);

// Parses "catmull-clark", "cc", "loop"; throws std::invalid_argument otherwise.
Scheme parse_scheme(const std::string& name);

}  // namespace strale::mesh
