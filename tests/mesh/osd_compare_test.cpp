// Strale's refinement and limit against OpenSubdiv 3.5 on the same control meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "geometry/mesh/limit.h"
#include "geometry/mesh/operations.h"
#include "geometry/mesh/primitives.h"
#include "osd_oracle.h"

namespace strale::mesh {
namespace {

using test::match_levels;
using test::osd_limit;
using test::osd_refine;

double scale_of(const Mesh& m) {
  double s = 1e-300;
  for (const Vec3& p : m.positions()) s = std::max(s, math::max_component(math::abs(p)));
  return s;
}

// Refines with both libraries and checks positions at every level, then the limit.
void compare(const Mesh& control, SubdivisionOptions o, int levels, bool check_limit = true) {
  SCOPED_TRACE(::testing::Message() << "levels " << levels);
  std::vector<Mesh> ours{control};
  for (int l = 0; l < levels; ++l) ours.push_back(subdivide_once(ours.back(), o));
  auto osd = osd_refine(control, o, levels);
  std::vector<std::vector<Index>> vmap;
  std::string msg;
  ASSERT_TRUE(match_levels(osd, ours, o, vmap, msg)) << msg;
  const double tol = 1e-9 * scale_of(control);
  for (int l = 1; l <= levels; ++l) {
    double worst = 0;
    for (Index v = 0; v < ours[l].num_vertices(); ++v)
      worst = std::max(worst, length(ours[l].position(v) - osd.levels[l][vmap[l][v]].vec()));
    EXPECT_LE(worst, tol) << "level " << l;
    // Euler characteristic is kept by refinement.
    EXPECT_EQ(ours[l].stats().euler, control.stats().euler);
    EXPECT_EQ(ours[l].boundary_loops(), control.boundary_loops());
  }
  if (!check_limit) return;
  std::vector<Vec3> pos, t1, t2;
  osd_limit(osd, pos, t1, t2);
  const Mesh& last = ours.back();
  LimitSurface lim = limit_surface(last, o);
  double worst = 0, worst_n = 0;
  int compared_normals = 0;
  for (Index v = 0; v < last.num_vertices(); ++v) {
    const Index w = vmap[levels][v];
    worst = std::max(worst, length(lim.positions[v] - pos[w]));
    // Normals where the tangent plane is unambiguous: no sharp interior edge, no sharp
    // vertex (at such corners OpenSubdiv takes the first face's plane, we the ring's).
    bool plain = last.vertex_sharpness(v) == 0;
    int faces = 0;
    Index h0 = last.vertex_halfedge(v), h = h0;
    do {
      ++faces;
      if (last.twin(h) != kNone && last.edge_sharpness(last.edge_of(h)) > 0) plain = false;
      Index p = last.prev(h);
      if (last.twin(p) == kNone) break;
      if (last.edge_sharpness(last.edge_of(p)) > 0) plain = false;
      h = last.twin(p);
    } while (h != h0);
    // (A boundary corner of one face is kept: both take that face's plane.)
    if (!last.is_boundary_vertex(v) && faces < 3) plain = false;
    if (!plain) continue;
    const Vec3 n = math::normalize(cross(t1[w], t2[w]));
    worst_n = std::max(worst_n, length(lim.normals[v] - n));
    // On a boundary the first tangent is defined the same way (along the leading boundary
    // edge): it must point as OpenSubdiv's, whose scale differs. Inside, the first edge is
    // each library's own choice.
    if (last.is_boundary_vertex(v))
      worst_n = std::max(worst_n, length(lim.tangents[v] - math::normalize(t1[w])));
    EXPECT_LT(std::fabs(dot(lim.tangents[v], lim.normals[v])), 1e-12);
    ++compared_normals;
  }
  EXPECT_LE(worst, tol) << "limit positions";
  EXPECT_LE(worst_n, 1e-9) << "limit normals and tangents (" << compared_normals << " compared)";
  EXPECT_GT(compared_normals, 0);
}

const SubdivisionOptions kCC{Scheme::CatmullClark, BoundaryRule::EdgeAndCorner};
const SubdivisionOptions kCCEdge{Scheme::CatmullClark, BoundaryRule::EdgeOnly};
const SubdivisionOptions kLoop{Scheme::Loop, BoundaryRule::EdgeAndCorner};
const SubdivisionOptions kLoopEdge{Scheme::Loop, BoundaryRule::EdgeOnly};

// A slightly irregular copy, so that symmetric cancellations cannot hide a wrong weight.
Mesh jitter(Mesh m) {
  unsigned s = 12345;
  for (Vec3& p : m.positions())
    for (int i = 0; i < 3; ++i) {
      s = s * 1103515245u + 12345u;
      p[i] += 0.05 * ((s >> 16 & 0x7fff) / 32767.0 - 0.5);
    }
  return m;
}

Mesh without_faces(const Mesh& m, std::vector<Index> drop) {
  std::vector<std::vector<Index>> faces;
  for (Index f = 0; f < m.num_faces(); ++f)
    if (std::find(drop.begin(), drop.end(), f) == drop.end()) {
      auto fv = m.face_vertices(f);
      faces.emplace_back(fv.begin(), fv.end());
    }
  return Mesh::from_faces(m.positions(), faces);
}

void crease(Mesh& m, Index a, Index b, float s) {
  Index e = m.find_edge(a, b);
  ASSERT_NE(e, kNone);
  m.set_edge_sharpness(e, s);
}

TEST(OsdCatmullClark, ClosedCube) {
  for (int l = 1; l <= 4; ++l) compare(jitter(make_cube()), kCC, l);
}

TEST(OsdCatmullClark, ClosedTrianglesAndNgons) {
  // Tetrahedron: all triangles; pentagonal prism: n-gon caps; sphere: valence-7 poles.
  for (int l = 1; l <= 3; ++l) {
    compare(jitter(make_tetrahedron()), kCC, l);
    compare(jitter(make_cylinder(5)), kCC, l);
    compare(jitter(make_sphere(7, 4)), kCC, l);
  }
  compare(jitter(make_cylinder(7)), kCC, 4);
}

TEST(OsdCatmullClark, TorusGenusOne) {
  compare(jitter(make_torus(6, 5)), kCC, 3);
}

TEST(OsdCatmullClark, BoundariesAndHoles) {
  for (int l = 1; l <= 4; ++l) {
    compare(jitter(make_grid(3, 2)), kCC, l);
    compare(jitter(make_grid(3, 2)), kCCEdge, l);
  }
  // A grid with a hole in the middle, an open cylinder (two boundary loops) with n-gons.
  for (int l = 1; l <= 3; ++l) {
    compare(jitter(without_faces(make_grid(3, 3), {4})), kCC, l);
    compare(jitter(without_faces(make_cylinder(6), {6, 7})), kCCEdge, l);
    compare(jitter(without_faces(make_cylinder(5), {5})), kCC, l);
  }
}

TEST(OsdCatmullClark, CreasesSharpAndSemiSharp) {
  for (int l = 1; l <= 4; ++l) {
    Mesh m = jitter(make_cube());
    crease(m, 2, 3, 10.0f);  // infinitely sharp
    crease(m, 3, 7, 2.0f);   // sharp for two steps
    crease(m, 7, 6, 0.5f);   // semi-sharp
    crease(m, 0, 1, 1.5f);   // decays through a fraction
    crease(m, 1, 5, 2.25f);
    m.set_vertex_sharpness(4, 1.5f);  // semi-sharp corner
    compare(m, kCC, l);
  }
  // A crease ending inside a grid (a dart at its end), plus a corner of three creases.
  for (int l = 1; l <= 3; ++l) {
    Mesh g = jitter(make_grid(4, 4));
    crease(g, 6, 7, 3.0f);
    crease(g, 7, 8, 0.75f);
    crease(g, 12, 7, 1.0f);
    crease(g, 12, 13, 10.0f);
    crease(g, 12, 17, 10.0f);
    crease(g, 12, 11, 10.0f);
    compare(g, kCC, l);
  }
}

TEST(OsdLoop, Closed) {
  for (int l = 1; l <= 4; ++l) {
    compare(jitter(make_icosahedron()), kLoop, l);
    compare(jitter(make_tetrahedron()), kLoop, l);
  }
  // Valences 3..8 all appear in a triangulated cube and sphere.
  for (int l = 1; l <= 3; ++l) {
    compare(jitter(triangulate(make_cube(), TriangulateMode::Fan)), kLoop, l);
    compare(jitter(triangulate(make_sphere(8, 5), TriangulateMode::Fan)), kLoop, l);
    compare(jitter(make_octahedron()), kLoop, l);
  }
}

TEST(OsdLoop, BoundariesAndHoles) {
  for (int l = 1; l <= 4; ++l) {
    compare(jitter(triangulate(make_grid(3, 2))), kLoop, l);
    compare(jitter(triangulate(make_grid(3, 2))), kLoopEdge, l);
  }
  for (int l = 1; l <= 3; ++l) {
    compare(jitter(triangulate(without_faces(make_grid(4, 4), {5, 6}))), kLoop, l);
    compare(jitter(without_faces(make_icosahedron(), {0, 1, 2})), kLoopEdge, l);
    compare(jitter(without_faces(make_icosahedron(), {3})), kLoop, l);
  }
}

TEST(OsdLoop, CreasesSharpAndSemiSharp) {
  for (int l = 1; l <= 4; ++l) {
    Mesh m = jitter(make_icosahedron());
    crease(m, 0, 11, 10.0f);
    crease(m, 11, 5, 2.0f);
    crease(m, 5, 0, 0.5f);
    crease(m, 1, 7, 1.25f);
    crease(m, 3, 9, 3.0f);
    crease(m, 3, 4, 3.0f);
    crease(m, 3, 2, 3.0f);  // three creases meet at 3: a corner
    m.set_vertex_sharpness(8, 0.75f);
    compare(m, kLoop, l);
  }
}

TEST(OsdModelled, WalkThroughAndExtrudedMeshes) {
  // The notes' control mesh (centre-triangulated cube, top extruded twice): valences 3 to 8.
  Mesh egg = triangulate(make_cube(), TriangulateMode::Centre);
  Selection top = select_by_normal(egg, {0, 1, 0});
  for (int k = 0; k < 2; ++k) {
    egg = extrude(egg, top, {0.5});
    top.resize(egg.num_faces(), 0);
  }
  for (int l = 1; l <= 3; ++l) {
    compare(egg, kLoop, l);
    compare(egg, kCC, l);  // Catmull-Clark on triangles
  }
  // A beveled cylinder: quads and heptagons together, with a creased rim.
  Mesh cyl = make_cylinder(7);
  Selection cap = select_by_normal(cyl, {0, 1, 0});
  cyl = extrude(cyl, cap, {0.3, 0.4});
  cap.resize(cyl.num_faces(), 0);
  crease_selection_border(cyl, cap, 1.5f);
  for (int l = 1; l <= 3; ++l) compare(jitter(cyl), kCC, l);
}

}  // namespace
}  // namespace strale::mesh
