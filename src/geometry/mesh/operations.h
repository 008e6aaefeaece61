// Modelling operations in the manner of Art of Illusion's triangle/polygon mesh editor.
// Each returns a new mesh (adjacency rebuilt) and keeps the creases of edges it keeps.
#pragma once

#include <vector>

#include "geometry/mesh/mesh.h"

namespace strale::mesh {

// One flag per face.
using Selection = std::vector<char>;

enum class TriangulateMode {
  Fan,     // n-2 triangles per n-gon from its first vertex
  Centre,  // n triangles around a new vertex at the face centroid (as Art of Illusion's
           // conversion of a cube gives four triangles per side)
};

// Triangles stay as they are. `selection`, if given, is mapped to the new faces.
Mesh triangulate(const Mesh& mesh, TriangulateMode mode = TriangulateMode::Fan,
                 Selection* selection = nullptr);

Selection select_all(const Mesh& mesh);
// Faces listed by index; throws MeshError for an index out of range.
Selection select_faces(const Mesh& mesh, const std::vector<Index>& faces);
// Faces whose unit normal is within `max_angle_degrees` of `direction`.
Selection select_by_normal(const Mesh& mesh, const Vec3& direction,
                           double max_angle_degrees = 30.0);
// Faces whose centroid lies on the side of the plane dot(normal, p) = offset that
// `normal` points to.
Selection select_by_plane(const Mesh& mesh, const Vec3& normal, double offset);

struct ExtrudeOptions {
  double distance = 0.0;    // along the selection's mean normal (each face's own if individual)
  double inset = 0.0;       // bevel: fraction of the way moved vertices go toward their face
                            // group's centroid, in 0..1
  bool individual = false;  // extrude each face on its own instead of the selection as a whole
};

// Bevel/Extrude Selection: the selected faces move out and new side faces join them to the
// rest along the selection's border (two triangles per border edge on a triangle mesh, else a
// quad). The selection keeps its face indices, so extruding again moves it further.
Mesh extrude(const Mesh& mesh, const Selection& selection, const ExtrudeOptions& options);

// Reverses the orientation of every face.
Mesh flip(const Mesh& mesh);

// Merges vertices closer than `tolerance`, drops repeated corners and faces left with fewer
// than three. Throws MeshError if the result is not manifold.
Mesh weld(const Mesh& mesh, double tolerance);

// Unit vertex normals: face normals weighted by the corner angle.
std::vector<Vec3> vertex_normals(const Mesh& mesh);

// Sets the sharpness of the edges on the border of the selection (between selected and
// other faces, or on the mesh boundary).
void crease_selection_border(Mesh& mesh, const Selection& selection, float sharpness);

// Copies edge creases of `from` to the edges of `to` that join the same vertices, and vertex
// sharpness; vertex_map (from's index -> to's, kNone if gone) defaults to the identity.
void copy_creases(const Mesh& from, Mesh& to, const std::vector<Index>* vertex_map = nullptr);

}  // namespace strale::mesh
