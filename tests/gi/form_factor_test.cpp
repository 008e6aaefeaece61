// Form factors against Howell's catalogue, for the analytic formula and the three model methods.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "closed_forms.h"
#include "gi/form_factor.h"
#include "gi/form_factor_matrix.h"
#include "gi/hemicube.h"
#include "gi/patch_grid.h"
#include "gi/visibility.h"

namespace strale::gi {
namespace {

using test::opposed_rectangles;
using test::parallel_rectangles;
using test::perpendicular_rectangles;

TEST(ClosedForms, CatalogueValuesAsPublished) {
  EXPECT_NEAR(opposed_rectangles(1, 1, 1), 0.199825, 1e-6);
  EXPECT_NEAR(perpendicular_rectangles(1, 1, 1), 0.200044, 1e-6);
  EXPECT_NEAR(opposed_rectangles(1, 1, 2), 0.068590, 1e-6);
  EXPECT_NEAR(parallel_rectangles(0, 1, 0, 1, 0, 1, 0, 1, 1), 0.199825, 1e-6);
}

TEST(PointToPolygon, CornerOfRectangle) {
  // dA at the origin facing +z; rectangle [0, a] x [0, b] at height c.
  for (double a : {0.5, 1.0, 3.0}) {
    for (double c : {0.25, 1.0, 4.0}) {
      const Poly r{{0, 0, c}, {a, 0, c}, {a, 2, c}, {0, 2, c}};
      EXPECT_NEAR(point_to_polygon({0, 0, 0}, {0, 0, 1}, r),
                  test::point_to_corner_rectangle(a, 2, c), 1e-12);
    }
  }
}

TEST(PointToPolygon, CoaxialDisc) {
  // The disc as 4096 fan triangles (additive), against R^2 / (R^2 + H^2).
  const double R = 1.5, H = 2.0;
  const int n = 4096;
  double f = 0;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * std::numbers::pi * k / n, a1 = 2 * std::numbers::pi * (k + 1) / n;
    const Poly t{{0, 0, H},
                 {R * std::cos(a0), R * std::sin(a0), H},
                 {R * std::cos(a1), R * std::sin(a1), H}};
    f += point_to_polygon({0, 0, 0}, {0, 0, 1}, t);
  }
  EXPECT_NEAR(f, R * R / (R * R + H * H), 1e-6);
}

TEST(PointToPolygon, PartBehindThePlaneIsCutOff) {
  // A square standing across dA's plane: only its upper half counts, which is the corner formula
  // for the perpendicular case: a wall x = 1 from z = -1 to 1 seen from the origin facing +z.
  const Poly wall{{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}};
  const Poly upper{{1, -1, 0}, {1, 1, 0}, {1, 1, 1}, {1, -1, 1}};
  EXPECT_NEAR(point_to_polygon({0, 0, 0}, {0, 0, 1}, wall),
              point_to_polygon({0, 0, 0}, {0, 0, 1}, upper), 1e-15);
  EXPECT_GT(point_to_polygon({0, 0, 0}, {0, 0, 1}, wall), 0.05);
}

// Unit squares from the origin, the source facing +z.
Poly square(double side, double z, double offset = 0) {
  const double a = offset, b = offset + side;
  return Poly{{a, a, z}, {b, a, z}, {b, b, z}, {a, b, z}};
}

TEST(PolygonToPolygon, ParallelUnitSquares) {
  EXPECT_NEAR(polygon_to_polygon(square(1, 0), square(1, 1), 2), 0.199825, 2e-6);
}

TEST(PolygonToPolygon, PerpendicularSquaresSharingAnEdge) {
  const Poly wall{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  // The shared edge makes the integrand logarithmic: error falls with subdivision.
  const double exact = 0.200044;
  double last = 1;
  for (int levels : {1, 3, 5}) {
    const double err = std::fabs(polygon_to_polygon(square(1, 0), wall, levels) - exact);
    EXPECT_LT(err, last);
    last = err;
  }
  EXPECT_LT(last, 2e-5);
}

TEST(PolygonToPolygon, SmallSquareUnderLargeOne) {
  // 1 x 1 centred under 2 x 2 at distance 1, both ways (reciprocity: F21 = F12 / 4).
  const double f12 = parallel_rectangles(-0.5, 0.5, -0.5, 0.5, -1, 1, -1, 1, 1);
  EXPECT_NEAR(f12, 0.517653, 1e-6);
  EXPECT_NEAR(polygon_to_polygon(square(1, 0, -0.5), square(2, 1, -1), 1), f12, 1e-6);
  const Poly big_down{{-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}};
  EXPECT_NEAR(polygon_to_polygon(big_down, square(1, 0, -0.5), 2), f12 / 4, 1e-6);
}

TEST(PolygonToPolygon, BoxEndFace) {
  // 1 x 1 x 2 box: from the end face z = 0 (facing +z) to the far end and to one side.
  const Poly side{{1, 0, 0}, {1, 0, 2}, {1, 1, 2}, {1, 1, 0}};
  EXPECT_NEAR(polygon_to_polygon(square(1, 0), square(1, 2), 1), 0.068590, 1e-6);
  EXPECT_NEAR(polygon_to_polygon(square(1, 0), side, 5), 0.232853, 5e-5);
}

// ------------------------------------------------------------------ whole models

const PatchMaterial kGrey{{0, 0, 0}, {0.5, 0.5, 0.5}, 0, true};

// Two parallel unit squares at distance 1, n x n elements each, facing each other; the lower
// is surface 0, the upper surface 1.
Model facing_squares(int n) {
  Model m;
  m.surfaces = {{1, Side::Front, ""}, {2, Side::Front, ""}};
  add_parallelogram(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, n, n, kGrey);
  PatchMaterial top = kGrey;
  top.surface = 1;
  add_parallelogram(m, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, n, n, top);
  return m;
}

// Area-weighted F from surface a to surface b.
double surface_factor(const Model& m, const FormFactors& F, Index a, Index b) {
  double num = 0, den = 0;
  for (Index i = 0; i < m.size(); ++i) {
    if (m.elements[i].surface != a) continue;
    den += m.elements[i].area;
    for (Index j = 0; j < m.size(); ++j)
      if (m.elements[j].surface == b) num += m.elements[i].area * F(i, j);
  }
  return num / den;
}

TEST(FormFactorMatrix, AnalyticAndRaycastOnSubdividedSquares) {
  const Model m = facing_squares(4);
  const Visibility vis(m);
  for (FormFactorMethod method : {FormFactorMethod::Analytic, FormFactorMethod::Raycast}) {
    FormFactorOptions o;
    o.method = method;
    const FormFactors F = compute_form_factors(m, o, &vis);
    EXPECT_NEAR(surface_factor(m, F, 0, 1), 0.199825, 1e-5);
    // Reciprocity, pair by pair.
    for (Index i = 0; i < m.size(); ++i)
      for (Index j = 0; j < m.size(); ++j)
        EXPECT_NEAR(m.elements[i].area * F(i, j), m.elements[j].area * F(j, i), 1e-8);
  }
}

TEST(FormFactorMatrix, HemicubeConvergesWithResolution) {
  // Elements well apart compared with their size: the point-to-area error is small, what is
  // left is the pixel aliasing, which falls as the resolution grows.
  const Model m = facing_squares(8);
  double last = 1;
  for (int res : {16, 64, 256}) {
    FormFactorOptions o;
    o.method = FormFactorMethod::Hemicube;
    o.hemicube_resolution = res;
    const double err =
        std::fabs(surface_factor(m, compute_form_factors(m, o, nullptr), 0, 1) - 0.199825);
    EXPECT_LT(err, last) << res;
    last = err;
  }
  EXPECT_LT(last, 2e-3);
}

TEST(Hemicube, DeltaFormFactorsSumToOne) {
  EXPECT_NEAR(Hemicube(64).total(), 1.0, 2e-4);
  EXPECT_NEAR(Hemicube(512).total(), 1.0, 1e-5);
}

// The inside of the box [0, sx] x [0, sy] x [0, sz], faces cut into elements of about `size`,
// normals inward; surface k is face k.
Model closed_box(double sx, double sy, double sz, double size) {
  Model m;
  auto face = [&](Vec3 o, Vec3 u, Vec3 v) {
    PatchMaterial mat = kGrey;
    mat.surface = Index(m.surfaces.size());
    m.surfaces.push_back({int(m.surfaces.size()) + 1, Side::Back, ""});
    add_parallelogram(m, o, u, v, divisions(length(u), size), divisions(length(v), size), mat);
  };
  const Vec3 X{sx, 0, 0}, Y{0, sy, 0}, Z{0, 0, sz};
  face({0, 0, 0}, X, Y);  // z = 0, normal +z
  face(Z, Y, X);          // z = sz, normal -z
  face({0, 0, 0}, Y, Z);  // x = 0, normal +x
  face(X, Z, Y);          // x = sx, normal -x
  face({0, 0, 0}, Z, X);  // y = 0, normal +y
  face(Y, X, Z);          // y = sy, normal -y
  return m;
}

TEST(FormFactorMatrix, RowsOfAClosedBoxSumToOne) {
  const Model m = closed_box(1, 1, 2, 0.34);
  for (Index e = 0; e < m.size(); ++e)
    ASSERT_GT(dot(m.elements[e].normal, Vec3{0.5, 0.5, 1} - m.elements[e].center), 0);
  const Visibility vis(m);
  struct Case {
    FormFactorMethod method;
    double tol;
  };
  for (Case c : {Case{FormFactorMethod::Analytic, 2e-4}, Case{FormFactorMethod::Raycast, 2e-4},
                 Case{FormFactorMethod::Hemicube, 2e-4}}) {
    FormFactorOptions o;
    o.method = c.method;
    const FormFactors F = compute_form_factors(m, o, &vis);
    for (Index i = 0; i < m.size(); ++i) EXPECT_NEAR(F.row_sum(i), 1.0, c.tol) << i;
  }
}

TEST(FormFactorMatrix, BoxEndFaceThroughTheModel) {
  const Model m = closed_box(1, 1, 2, 0.25);
  FormFactorOptions o;
  o.method = FormFactorMethod::Analytic;
  const FormFactors F = compute_form_factors(m, o, nullptr);
  EXPECT_NEAR(surface_factor(m, F, 0, 1), 0.068590, 1e-5);
  for (Index side = 2; side < 6; ++side) EXPECT_NEAR(surface_factor(m, F, 0, side), 0.232853, 1e-4);
}

TEST(FormFactorMatrix, AnOccluderBlocksRaycastAndHemicube) {
  // A larger opaque square halfway between the two: nothing passes.
  Model m = facing_squares(2);
  m.surfaces.push_back({3, Side::Front, ""});
  PatchMaterial wall = kGrey;
  wall.surface = 2;
  add_parallelogram(m, {-1, -1, 0.5}, {0, 3, 0}, {3, 0, 0}, 1, 1, wall);  // facing down
  const Visibility vis(m);
  for (FormFactorMethod method : {FormFactorMethod::Raycast, FormFactorMethod::Hemicube}) {
    FormFactorOptions o;
    o.method = method;
    const FormFactors F = compute_form_factors(m, o, &vis);
    EXPECT_EQ(surface_factor(m, F, 0, 1), 0.0);
    EXPECT_GT(surface_factor(m, F, 0, 2), 0.5);
  }
  // Analytic sees through it, by definition.
  FormFactorOptions o;
  o.method = FormFactorMethod::Analytic;
  EXPECT_NEAR(surface_factor(m, compute_form_factors(m, o, nullptr), 0, 1), 0.199825, 1e-5);
}

TEST(Visibility, SegmentsAgainstOneSquare) {
  Model m;
  m.surfaces = {{1, Side::Front, ""}};
  add_parallelogram(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 3, kGrey);
  const Visibility vis(m);
  EXPECT_EQ(vis.triangles(), 18u);
  EXPECT_FALSE(vis.visible({0.5, 0.5, -1}, {0.5, 0.5, 1}));
  EXPECT_TRUE(vis.visible({1.5, 0.5, -1}, {1.5, 0.5, 1}));
  EXPECT_TRUE(vis.visible({0.5, 0.5, 0.5}, {0.5, 0.5, 1}));
  EXPECT_EQ(vis.nearest({0.1, 0.1, 1}, {0, 0, -1}, 0, 10), 0);
}

}  // namespace
}  // namespace strale::gi
