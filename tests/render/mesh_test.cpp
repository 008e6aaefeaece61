// The triangle-mesh shape and the creation step for meshes, NURBS and subdivision surfaces:
// a meshed box against the box primitive, the internal BVH against brute force, an exact NURBS
// sphere against its radius, POV-Ray's inside_vector rule, and errors with locations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "render/build.h"
#include "render/build_surfaces.h"
#include "shapes/box.h"
#include "shapes/csg.h"
#include "shapes/mesh.h"
#include "shapes/sphere.h"

using namespace strale;
using math::Vec3;
using math::Vec4;

namespace {

// The cube [-1, 1]^3 as 12 triangles wound counter-clockwise seen from outside.
scene::Mesh box_mesh() {
  scene::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    for (const std::array<int, 3> t : {std::array<int, 3>{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}) {
      Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
      Vec3 n = cross(b - a, c - a);
      if (dot(n, a + b + c) < 0)
        m.faces.push_back({t[0], t[2], t[1]});
      else
        m.faces.push_back(t);
    }
  return m;
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    Vec3 v{g(rng), g(rng), g(rng)};
    if (length(v) > 1e-6) return normalize(v);
  }
}

scene::SourceLocation here(int line) {
  return {std::make_shared<const std::string>("scene.pov"), line, 5};
}

TEST(MeshShape, BoxMeshMatchesBoxPrimitive) {
  scene::Mesh m = box_mesh();
  m.inside_vector = Vec3{0.3, 0.7, 0.1};
  shapes::Mesh mesh(render::mesh_input(m, {}, here(1)));
  shapes::Box box({-1, -1, -1}, {1, 1, 1});
  ASSERT_EQ(mesh.triangle_count(), 12u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 o = random_unit(rng) * 4.0;
    Vec3 target{u(rng), u(rng), u(rng)};
    math::Ray ray{o, normalize(target - o)};
    shapes::Hit hm, hb;
    bool a = mesh.intersect(ray, shapes::kMinT, 1e30, hm);
    bool b = box.intersect(ray, shapes::kMinT, 1e30, hb);
    ASSERT_EQ(a, b) << i;
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(hm.t, hb.t, 1e-9);
    EXPECT_NEAR(dot(hm.normal, hb.normal), 1.0, 1e-12) << "outward flat normals";
  }
  EXPECT_GT(hits, 5000);
  // POV-Ray's inside rule against the solid box.
  std::uniform_real_distribution<double> p(-1.4, 1.4);
  for (int i = 0; i < 5000; ++i) {
    Vec3 q{p(rng), p(rng), p(rng)};
    bool in = std::fabs(q.x) < 1 && std::fabs(q.y) < 1 && std::fabs(q.z) < 1;
    EXPECT_EQ(mesh.inside(q), in) << q.x << " " << q.y << " " << q.z;
  }
  // Without inside_vector a mesh has no inside.
  shapes::Mesh open(render::mesh_input(box_mesh(), {}, here(1)));
  EXPECT_FALSE(open.inside({0, 0, 0}));
}

// A mesh with inside_vector is a solid in CSG: box-mesh minus a sphere hits where the box
// primitive minus the same sphere does.
TEST(MeshShape, SolidMeshInCsgDifference) {
  scene::Mesh m = box_mesh();
  m.inside_vector = Vec3{0.2, 0.9, 0.3};
  auto make = [&](bool mesh) {
    std::vector<std::unique_ptr<shapes::Shape>> kids;
    if (mesh)
      kids.push_back(std::make_unique<shapes::Mesh>(render::mesh_input(m, {}, here(1))));
    else
      kids.push_back(std::make_unique<shapes::Box>(Vec3{-1, -1, -1}, Vec3{1, 1, 1}));
    auto sphere = std::make_unique<shapes::Sphere>(Vec3{1, 1, -1}, 1.2);
    sphere->inverted = true;
    kids.push_back(std::move(sphere));
    return std::make_unique<shapes::Csg>(shapes::CsgOp::Intersection, std::move(kids));
  };
  auto a = make(true), b = make(false);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    Vec3 o = random_unit(rng) * 5.0;
    math::Ray ray{o, normalize(Vec3{u(rng), u(rng), u(rng)} - o)};
    shapes::Hit ha, hb;
    bool fa = a->intersect(ray, shapes::kMinT, 1e30, ha);
    bool fb = b->intersect(ray, shapes::kMinT, 1e30, hb);
    ASSERT_EQ(fa, fb) << i;
    if (!fa) continue;
    ++hits;
    EXPECT_NEAR(ha.t, hb.t, 1e-9);
  }
  EXPECT_GT(hits, 1000);
}

TEST(MeshShape, BoxMeshAllHitsAndTransform) {
  // Scaled by 2 and moved: the creation step bakes the transform into the vertices.
  math::Transform w = math::Transform::scale({2, 2, 2}).then(math::Transform::translate({1, 0, 0}));
  shapes::Mesh mesh(render::mesh_input(box_mesh(), w, here(1)));
  math::Ray ray{{1.3, 0.2, -10}, {0, 0, 1}};
  std::vector<shapes::Hit> all;
  mesh.intersect_all(ray, shapes::kMinT, all);
  ASSERT_EQ(all.size(), 2u);
  double t0 = std::min(all[0].t, all[1].t), t1 = std::max(all[0].t, all[1].t);
  EXPECT_NEAR(t0, 8, 1e-12);
  EXPECT_NEAR(t1, 12, 1e-12);
  EXPECT_NEAR(mesh.bounds().lo.x, -1, 1e-12);
  EXPECT_NEAR(mesh.bounds().hi.x, 3, 1e-12);
}

TEST(MeshShape, BvhMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5, 5), s(-0.6, 0.6);
  shapes::MeshInput in;
  for (int i = 0; i < 3000; ++i) {
    Vec3 c{u(rng), u(rng), u(rng)};
    auto k = static_cast<std::uint32_t>(in.positions.size());
    for (int j = 0; j < 3; ++j) in.positions.push_back(c + Vec3{s(rng), s(rng), s(rng)});
    shapes::MeshTriangle t;
    t.v = {k, k + 1, k + 2};
    in.triangles.push_back(t);
  }
  shapes::Mesh mesh(in);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    Vec3 o = random_unit(rng) * 9.0;
    math::Ray ray{o, normalize(Vec3{u(rng), u(rng), u(rng)} * 0.5 - o)};
    shapes::Hit a, b;
    bool ha = mesh.intersect(ray, shapes::kMinT, 1e30, a);
    bool hb = mesh.intersect_brute_force(ray, shapes::kMinT, 1e30, b);
    ASSERT_EQ(ha, hb) << i;
    if (!ha) continue;
    ++hits;
    EXPECT_EQ(a.t, b.t);
    // All hits: as many as brute force finds (each triangle at most once).
    std::vector<shapes::Hit> all;
    mesh.intersect_all(ray, shapes::kMinT, all);
    int brute = 0;
    for (const auto& t : in.triangles) {
      shapes::MeshInput one;
      one.positions = {in.positions[t.v[0]], in.positions[t.v[1]], in.positions[t.v[2]]};
      one.triangles = {shapes::MeshTriangle{{0, 1, 2}}};
      shapes::Mesh m1(one);
      shapes::Hit h;
      brute += m1.intersect_brute_force(ray, shapes::kMinT, 1e30, h);
    }
    EXPECT_EQ(static_cast<int>(all.size()), brute);
    if (i > 200) break;  // the all-hits oracle is quadratic; a few hundred rays suffice
  }
  EXPECT_GT(hits, 50);
}

TEST(MeshShape, SmoothNormalsInterpolateAndUv) {
  shapes::MeshInput in;
  in.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  in.normals = {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}};
  in.uvs = {{0, 0}, {1, 0}, {0, 1}};
  shapes::MeshTriangle t;
  t.v = {0, 1, 2};
  t.n = {0, 1, 2};
  t.uv = {0, 1, 2};
  in.triangles = {t};
  shapes::Mesh mesh(in);
  math::Ray ray{{0.25, 0.5, -3}, {0, 0, 1}};
  shapes::Hit h;
  shapes::Mesh::Detail d;
  ASSERT_TRUE(mesh.intersect_detail(ray, shapes::kMinT, 1e30, h, d));
  EXPECT_NEAR(h.t, 3, 1e-12);
  // Barycentric weights (0.25, 0.25, 0.5) of the unit normals.
  Vec3 want = normalize(normalize(Vec3{0, 0, -1}) * 0.25 + normalize(Vec3{1, 0, -1}) * 0.25 +
                        normalize(Vec3{0, 1, -1}) * 0.5);
  EXPECT_NEAR(dot(h.normal, want), 1, 1e-12);
  EXPECT_NEAR(d.uv.x, 0.25, 1e-12);
  EXPECT_NEAR(d.uv.y, 0.5, 1e-12);
}

// The exact NURBS sphere: a degree-2 semicircle swept by the degree-2 circle.
scene::NurbsSurface nurbs_sphere(double r, double tolerance) {
  const double s = std::sqrt(0.5);
  // North to south, so that du x dv points outward.
  const double prof[5][3] = {{0, 1, 1}, {1, 1, s}, {1, 0, 1}, {1, -1, s}, {0, -1, 1}};
  const double circ[9][3] = {{1, 0, 1},   {1, 1, s},  {0, 1, 1},  {-1, 1, s}, {-1, 0, 1},
                             {-1, -1, s}, {0, -1, 1}, {1, -1, s}, {1, 0, 1}};
  scene::NurbsSurface n;
  n.degree_u = n.degree_v = 2;
  n.count_u = 5;
  n.count_v = 9;
  n.knots_u = {0, 0, 0, 1, 1, 2, 2, 2};
  n.knots_v = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  for (const auto& p : prof)
    for (const auto& c : circ) {
      double w = p[2] * c[2];
      Vec3 q{r * p[0] * c[0], r * p[0] * c[1], r * p[1]};
      n.points.push_back({q.x * w, q.y * w, q.z * w, w});
    }
  n.tolerance = tolerance;
  return n;
}

TEST(MeshShape, NurbsSphereMatchesRadius) {
  const double tol = 1e-3;
  shapes::Mesh mesh(render::nurbs_input(nurbs_sphere(2, tol), {}, here(1)));
  EXPECT_GT(mesh.triangle_count(), 100u);
  std::printf("NURBS sphere r=2 tol %g: %zu triangles\n", tol, mesh.triangle_count());
  std::mt19937 rng(3);
  for (int i = 0; i < 5000; ++i) {
    Vec3 o = random_unit(rng) * 6.0;
    Vec3 aim = random_unit(rng) * 1.5;
    math::Ray ray{o, normalize(aim - o)};
    shapes::Hit h;
    ASSERT_TRUE(mesh.intersect(ray, shapes::kMinT, 1e30, h)) << i;
    Vec3 p = ray.at(h.t);
    double r = length(p);
    // Chords lie inside the sphere, at most the tolerance away from it.
    EXPECT_LE(r, 2 + 1e-9);
    EXPECT_GE(r, 2 - tol - 1e-9);
    // Interpolated surface normals: radial, outward.
    EXPECT_GT(dot(h.normal, p / r), 1 - 1e-3);
  }
}

// Adaptive levels: a cube of side 2 needs three halvings for edges of at most 0.25, so it gets
// 6 * 4^3 quads (two triangles each) whatever larger cap is given.
TEST(MeshShape, SubdivisionMaxEdgeChoosesLevels) {
  scene::SubdivisionSurface s;
  for (int i = 0; i < 8; ++i)
    s.points.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  s.levels = 6;
  s.max_edge_length = 0.25;
  shapes::Mesh m(render::subdivision_input(s, {}, here(1)));
  EXPECT_EQ(m.triangle_count(), 6u * 64 * 2);
  s.levels = 2;  // the cap wins
  shapes::Mesh capped(render::subdivision_input(s, {}, here(1)));
  EXPECT_EQ(capped.triangle_count(), 6u * 16 * 2);
}

TEST(MeshShape, ErrorsNameTheObject) {
  scene::Mesh m = box_mesh();
  m.faces[3] = {0, 1, 99};
  try {
    render::mesh_input(m, {}, here(12));
    FAIL() << "no error";
  } catch (const render::BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.pov:12:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
  scene::NurbsSurface n = nurbs_sphere(1, 1e-3);
  n.knots_u[4] = 0.5;  // not non-decreasing
  EXPECT_THROW(render::nurbs_input(n, {}, here(3)), render::BuildError);
  scene::SubdivisionSurface sub;
  sub.mesh_file = "/nonexistent/egg.obj";
  try {
    render::subdivision_input(sub, {}, here(4));
    FAIL() << "no error";
  } catch (const render::BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.pov:4:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("egg.obj"), std::string::npos) << e.what();
  }
  scene::SubdivisionSurface quad;
  quad.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.faces = {{0, 1, 2, 3}};
  quad.scheme = scene::SubdivisionScheme::Loop;  // Loop needs triangles
  EXPECT_THROW(render::subdivision_input(quad, {}, here(5)), render::BuildError);
  quad.scheme = scene::SubdivisionScheme::CatmullClark;
  quad.creases = {{0, 2, 1}};  // a diagonal is no edge
  EXPECT_THROW(render::subdivision_input(quad, {}, here(5)), render::BuildError);
}

}  // namespace
