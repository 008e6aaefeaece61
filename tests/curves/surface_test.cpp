// NURBS surfaces: normals, Bezier patches and the triangle-mesh tessellation.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/curves/conics.h"
#include "geometry/curves/error.h"
#include "geometry/curves/surface_mesh.h"
#include "geometry/curves/surface_ops.h"
#include "surface_fixtures.h"

namespace sc = strale::curves;
namespace st = strale::curves::testing;
using strale::math::Vec2;
using strale::math::Vec3;
using strale::math::Vec4;

TEST(Surface, PartialsAndNormalsEqualFiniteDifferences) {
  for (const sc::NurbsSurface& s : {st::height_field(), st::quarter_cylinder()}) {
    const auto [u0, u1] = s.domain_u();
    const auto [v0, v1] = s.domain_v();
    for (double fu : {0.1, 0.45, 0.9})
      for (double fv : {0.2, 0.6, 0.95}) {
        const double u = u0 + (u1 - u0) * fu, v = v0 + (v1 - v0) * fv, h = 1e-6;
        const sc::SurfacePoint p = s.evaluate(u, v);
        EXPECT_LT(strale::math::length(p.position - s.point(u, v)), 1e-14);
        const Vec3 fdu = (s.point(u + h, v) - s.point(u - h, v)) / (2 * h);
        const Vec3 fdv = (s.point(u, v + h) - s.point(u, v - h)) / (2 * h);
        EXPECT_LT(strale::math::length(p.du - fdu), 1e-6 * (1 + strale::math::length(p.du)));
        EXPECT_LT(strale::math::length(p.dv - fdv), 1e-6 * (1 + strale::math::length(p.dv)));
        EXPECT_NEAR(strale::math::length(p.normal), 1, 1e-14);
      }
  }
  // The cylinder is exact: radius 2, normal radial (outwards for du x dv here: u turns
  // counter-clockwise, v goes up).
  const auto cyl = st::quarter_cylinder();
  for (int i = 0; i <= 50; ++i) {
    const auto p = cyl.evaluate(i / 50.0, 0.3);
    EXPECT_NEAR(std::hypot(p.position.x, p.position.y), 2, 1e-14);
    EXPECT_NEAR(p.position.z, 0.9, 1e-14);
    const Vec3 radial = strale::math::normalize({p.position.x, p.position.y, 0});
    EXPECT_NEAR(strale::math::dot(p.normal, radial), 1, 1e-12);
  }
}

TEST(Surface, SphereIsExactWithRadialNormalsEvenAtThePoles) {
  const auto s = st::unit_sphere();
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 20; ++j) {
      const auto p = s.evaluate(4.0 * i / 40, 2.0 * j / 20);
      EXPECT_NEAR(strale::math::length(p.position), 1, 1e-14);
      EXPECT_NEAR(strale::math::length(p.normal), 1, 1e-12);
      // du x dv points inwards for this orientation (u counter-clockwise, v upwards);
      // either way the normal is radial.
      EXPECT_GT(std::fabs(strale::math::dot(p.normal, p.position)), 1 - 1e-6) << i << " " << j;
    }
  sc::MeshOptions o;
  o.tolerance = 1e-3;
  const auto mesh = sc::tessellate_surface(s, {}, o);
  double worst = 0;
  for (size_t k = 0; k < mesh.positions.size(); ++k) {
    EXPECT_NEAR(strale::math::length(mesh.positions[k]), 1, 1e-14);
    worst = std::max(worst, 1 - std::fabs(strale::math::dot(mesh.normals[k], mesh.positions[k])));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Surface, BezierPatchesReproduceTheSurface) {
  const auto s = st::height_field();
  const auto bp = sc::to_bezier_patches(s);
  EXPECT_EQ(bp.segments_u, 2);
  EXPECT_EQ(bp.segments_v, 3);
  for (const auto& p : bp.patches)
    for (double a : {0.0, 0.3, 1.0})
      for (double b : {0.0, 0.6, 1.0}) {
        // Tensor de Casteljau: collapse rows in v, then the column in u.
        std::vector<Vec4> col;
        for (int i = 0; i <= 3; ++i) {
          std::vector<Vec4> row(p.net.begin() + i * 4, p.net.begin() + i * 4 + 4);
          for (int n = 4; n > 1; --n)
            for (int k = 0; k + 1 < n; ++k) row[k] = row[k] * (1 - b) + row[k + 1] * b;
          col.push_back(row[0]);
        }
        for (int n = 4; n > 1; --n)
          for (int k = 0; k + 1 < n; ++k) col[k] = col[k] * (1 - a) + col[k + 1] * a;
        const Vec3 want = s.point(p.u0 + (p.u1 - p.u0) * a, p.v0 + (p.v1 - p.v0) * b);
        EXPECT_LT(strale::math::length(col[0].project() - want), 1e-13);
      }
}

TEST(SurfaceMesh, VerticesOnSurfaceNormalsAndUvConsistent) {
  const auto cyl = st::quarter_cylinder();
  sc::MeshOptions o;
  o.tolerance = 1e-4;
  o.max_steps = 256;  // a quarter turn of radius 2 needs about 80 steps for 1e-4
  const auto mesh = sc::tessellate_surface(cyl, {}, o);
  ASSERT_GT(mesh.triangles.size(), 10u);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3& p = mesh.positions[i];
    EXPECT_NEAR(std::hypot(p.x, p.y), 2, 1e-13);
    EXPECT_GE(mesh.uvs[i].x, 0.0);
    EXPECT_LE(mesh.uvs[i].x, 1.0);
    EXPECT_NEAR(p.z, 3 * mesh.uvs[i].y, 1e-13);  // v maps to height
  }
  // Chord error within tolerance: triangle centroids are at most 1e-4 inside the radius.
  for (const auto& t : mesh.triangles) {
    const Vec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
    EXPECT_LT(2 - std::hypot(c.x, c.y), 1e-4);
    const Vec3 fn = strale::math::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                        mesh.positions[t[2]] - mesh.positions[t[0]]);
    EXPECT_GT(strale::math::dot(fn, mesh.normals[t[0]]), 0);  // counter-clockwise
  }
}

namespace {

double uv_area(const sc::TriangleMesh& m) {
  // For the height field x = u and y = v, so the xy area is the parameter area.
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &p = m.positions[t[0]], &q = m.positions[t[1]], &r = m.positions[t[2]];
    a += 0.5 * ((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y));
  }
  return a;
}

}  // namespace

TEST(SurfaceMesh, TrimmingKeepsExactlyTheTrimmedArea) {
  const auto s = st::height_field();
  sc::MeshOptions o;
  o.tolerance = 1e-2;
  // An outer square with a square hole: area 1.6 * 2.6 - 0.5 * 1.0.
  const sc::TrimLoop outer = {{0.2, 0.2}, {1.8, 0.2}, {1.8, 2.8}, {0.2, 2.8}};
  const sc::TrimLoop hole = {{0.7, 1.0}, {0.7, 2.0}, {1.2, 2.0}, {1.2, 1.0}};
  auto m = sc::tessellate_surface(s, {outer, hole}, o);
  EXPECT_NEAR(uv_area(m), 1.6 * 2.6 - 0.5, 1e-12);
  for (size_t i = 0; i < m.positions.size(); ++i)
    EXPECT_NEAR(m.positions[i].z, s.point(m.positions[i].x, m.positions[i].y).z, 1e-12);
  // Only a hole: the domain minus the hole.
  m = sc::tessellate_surface(s, {hole}, o);
  EXPECT_NEAR(uv_area(m), 2 * 3 - 0.5, 1e-12);
  // A circular trim from the exact NURBS circle: the polygon's area, which approaches pi r^2.
  const auto circle = sc::nurbs_circle({1, 1.5, 0}, 0.8);
  const sc::TrimLoop disc = sc::trim_loop_from_curve(circle, 64);
  m = sc::tessellate_surface(s, {disc}, o);
  EXPECT_NEAR(uv_area(m), sc::loop_area(disc), 1e-12);
  EXPECT_NEAR(uv_area(m), M_PI * 0.64, 2e-3);
  // A concave (L-shaped) outer loop.
  const sc::TrimLoop ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  m = sc::tessellate_surface(s, {ell}, o);
  EXPECT_NEAR(uv_area(m), 2 + 2, 1e-12);
}

TEST(TrimRegion, ExactAreaForAwkwardLoops) {
  std::vector<double> us, vs;
  for (int i = 0; i <= 8; ++i) us.push_back(0.25 * i);
  for (int j = 0; j <= 6; ++j) vs.push_back(0.5 * j);
  auto area = [&](const std::vector<sc::TrimLoop>& loops) {
    double a = 0;
    for (const auto& t : sc::triangulate_trimmed(loops, us, vs)) {
      const double ta =
          0.5 * ((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y));
      EXPECT_GT(ta, 0);  // counter-clockwise, no slivers of negative area
      a += ta;
      // Every triangle inside one grid cell.
      const double cu = std::floor(((t[0].x + t[1].x + t[2].x) / 3) / 0.25) * 0.25;
      const double cv = std::floor(((t[0].y + t[1].y + t[2].y) / 3) / 0.5) * 0.5;
      for (const Vec2& q : t) {
        EXPECT_GE(q.x, cu - 1e-12);
        EXPECT_LE(q.x, cu + 0.25 + 1e-12);
        EXPECT_GE(q.y, cv - 1e-12);
        EXPECT_LE(q.y, cv + 0.5 + 1e-12);
      }
    }
    return a;
  };
  // The domain boundary itself, with a hole whose vertices sit on grid lines.
  const sc::TrimLoop domain = {{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  const sc::TrimLoop hole = {{0.5, 1.0}, {0.5, 2.0}, {1.5, 2.0}, {1.5, 1.0}};
  EXPECT_NEAR(area({domain, hole}), 6 - 1, 1e-12);
  // A star (concave, vertices everywhere) and a triangle with a horizontal edge on a grid line.
  sc::TrimLoop star;
  for (int i = 0; i < 14; ++i) {
    const double r = i % 2 ? 0.45 : 0.95, a = i * M_PI / 7;
    star.push_back({1 + r * std::cos(a), 1.5 + r * std::sin(a)});
  }
  EXPECT_NEAR(area({star}), sc::loop_area(star), 1e-12);
  const sc::TrimLoop tri = {{0.1, 0.5}, {1.9, 0.5}, {1.0, 2.9}};
  EXPECT_NEAR(area({tri}), sc::loop_area(tri), 1e-12);
  // Two disjoint outer loops.
  const sc::TrimLoop a = {{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}},
                     b = {{1.1, 2.1}, {1.9, 2.1}, {1.5, 2.9}};
  EXPECT_NEAR(area({a, b}), sc::loop_area(a) + sc::loop_area(b), 1e-12);
}

TEST(SurfaceMesh, BadInput) {
  auto s = st::height_field();
  EXPECT_THROW(sc::tessellate_surface(s, {}, {0, 2, 64}), sc::CurveError);
  EXPECT_THROW(sc::tessellate_surface(s, {}, {1e-3, 0, 64}), sc::CurveError);
  s.points[3].w = -1;
  EXPECT_THROW(sc::tessellate_surface(s), sc::CurveError);
  const std::vector<Vec3> pts(6);
  EXPECT_THROW(sc::NurbsSurface::make(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, pts),
               sc::CurveError);  // 6 points for a 2 x 2 net
}
