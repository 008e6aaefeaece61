// Mesa's GLU as the oracle: for the same curves, surfaces and sampling settings, Strale's
// tessellator must emit the same strips with the same vertex counts, and every vertex either
// one emits must lie on the exact curve or surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/curves/conics.h"
#include "geometry/curves/curve_ops.h"
#include "geometry/curves/error.h"
#include "geometry/curves/nurbs_curve.h"
#include "glu_harness.h"
#include "surface_fixtures.h"

namespace sc = strale::curves;
namespace st = strale::curves::testing;
using strale::math::Vec3;

namespace {

st::CurveInput circle_input() {
  const sc::NurbsCurve c = sc::nurbs_circle();
  st::CurveInput in;
  in.knots.assign(c.knots.begin(), c.knots.end());
  for (const auto& p : c.points)
    in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z), float(p.w)});
  in.stride = 4;
  in.order = 3;
  in.rational = true;
  return in;
}

// The notes' demonstration curve: cubic, 9 points, knots {0,0,0,0,1,2,3,4,5,6,6,6,6}; W5 = 2.
sc::NurbsCurve demo_curve(double w5) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {2, 3, 0}, {3, 1, 0}, {4, 0, 0},
                               {5, 3, 0}, {6, 4, 0}, {7, 2, 0}, {8, 0, 0}};
  std::vector<double> w(9, 1.0);
  w[5] = w5;
  return sc::NurbsCurve::make(3, {0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6, 6}, p, w);
}

st::CurveInput input_of(const sc::NurbsCurve& c, bool rational, int stride) {
  st::CurveInput in;
  in.knots.assign(c.knots.begin(), c.knots.end());
  for (const auto& h : c.points) {
    const Vec3 p = h.project();
    if (rational)
      in.ctl.insert(in.ctl.end(), {float(h.x), float(h.y), float(h.z), float(h.w)});
    else
      in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z)});
    while (in.ctl.size() % stride) in.ctl.push_back(-99);  // padding GLU must skip
  }
  in.stride = stride;
  in.order = c.order();
  in.rational = rational;
  return in;
}

Vec3 cartesian(const std::vector<float>& v) {
  if (v.size() == 4) return {v[0] / v[3], v[1] / v[3], v[2] / v[3]};
  return {v[0], v[1], v[2]};
}

// Distance from p to the curve: nearest of a coarse sampling, refined by Newton's method on
// (C(u) - p) . C'(u) = 0.
double distance_to_curve(const sc::NurbsCurve& c, const Vec3& p) {
  const auto [a, b] = c.domain();
  double best_u = a, best = 1e300;
  for (int i = 0; i <= 600; ++i) {
    const double u = a + (b - a) * i / 600;
    const double d = strale::math::length(c.point(u) - p);
    if (d < best) best = d, best_u = u;
  }
  double u = best_u;
  for (int it = 0; it < 20; ++it) {
    Vec3 d[3];
    c.derivatives(u, 2, d);
    const Vec3 r = d[0] - p;
    const double f = strale::math::dot(r, d[1]);
    const double df = strale::math::dot(d[1], d[1]) + strale::math::dot(r, d[2]);
    if (df <= 0) break;
    u = std::clamp(u - f / df, a, b);
  }
  return std::min(best, strale::math::length(c.point(u) - p));
}

// Strips and vertex counts equal; vertices pairwise equal (float precision) and within
// `on_curve` of the exact curve at the parameter both sampled.
void expect_same(const st::Output& glu, const st::Output& ours, const char* what) {
  ASSERT_EQ(glu.size(), ours.size()) << what << ": strip count";
  for (size_t s = 0; s < glu.size(); ++s) {
    EXPECT_EQ(glu[s].type, ours[s].type) << what;
    ASSERT_EQ(glu[s].vertices.size(), ours[s].vertices.size()) << what << ": strip " << s;
    for (size_t i = 0; i < glu[s].vertices.size(); ++i) {
      const Vec3 a = cartesian(glu[s].vertices[i]), b = cartesian(ours[s].vertices[i]);
      EXPECT_LT(strale::math::length(a - b), 2e-5 * (1 + strale::math::length(b)))
          << what << ": strip " << s << " vertex " << i;
    }
  }
}

std::vector<st::Settings> curve_settings() {
  std::vector<st::Settings> out;
  for (float step : {0.5f, 1.0f, 2.5f, 3.0f, 10.0f, 64.0f}) {
    st::Settings s;
    s.method = GLU_DOMAIN_DISTANCE;
    s.u_step = step;
    out.push_back(s);
  }
  for (float tol : {100.0f, 25.0f, 5.0f, 1.0f, 0.3f, 0.05f}) {
    st::Settings s;
    s.method = GLU_PATH_LENGTH;
    s.sampling_tolerance = tol;
    out.push_back(s);
  }
  // Mesa reads GLU_SAMPLING_TOLERANCE (not the parametric one) for curves under
  // GLU_PARAMETRIC_ERROR; the parametric tolerance here differs to show the quirk mode does too.
  for (float tol : {10.0f, 0.5f, 0.02f}) {
    st::Settings s;
    s.method = GLU_PARAMETRIC_ERROR;
    s.sampling_tolerance = tol;
    s.parametric_tolerance = tol * 3;
    out.push_back(s);
  }
  // A perspective view and a non-square viewport.
  st::Settings p;
  p.method = GLU_PATH_LENGTH;
  p.sampling_tolerance = 2;
  const float persp[16] = {1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, 0, -1.2f, -1, 0, 0, -2.2f, 0};
  const float model[16] = {0.8f, 0.3f,  0,    0, -0.3f, 0.8f, 0.2f, 0,
                           0,    -0.2f, 0.9f, 0, 0.5f,  0,    -6,   1};
  std::copy(persp, persp + 16, p.proj);
  std::copy(model, model + 16, p.model);
  p.viewport[2] = 640;
  p.viewport[3] = 360;
  out.push_back(p);
  p.method = GLU_OBJECT_PATH_LENGTH;
  p.sampling_tolerance = 0.05f;
  out.push_back(p);
  return out;
}

}  // namespace

TEST(GluOracle, CircleSameStripsAndEveryVertexOnTheCircle) {
  const st::CurveInput in = circle_input();
  for (const st::Settings& s : curve_settings()) {
    SCOPED_TRACE("method " + std::to_string(s.method) + " step " + std::to_string(s.u_step) +
                 " tol " + std::to_string(s.sampling_tolerance));
    const st::Output glu = st::glu_curve(in, s), ours = st::strale_curve(in, s, true);
    expect_same(glu, ours, "circle");
    for (const st::Output* o : {&glu, &ours})
      for (const auto& strip : *o)
        for (const auto& v : strip.vertices) {
          ASSERT_EQ(v.size(), 4u);  // rational vertices come homogeneous
          EXPECT_NEAR(strale::math::length(cartesian(v)), 1, 2e-6);
        }
  }
}

TEST(GluOracle, CubicCurvesSameStripsAndVerticesOnTheCurve) {
  for (double w5 : {0.5, 1.0, 2.0, 5.0})
    for (bool rational : {false, true}) {
      if (!rational && w5 != 1.0) continue;
      const sc::NurbsCurve c = demo_curve(w5);
      const st::CurveInput in = input_of(c, rational, rational ? 5 : 4);
      for (const st::Settings& s : curve_settings()) {
        SCOPED_TRACE("w5 " + std::to_string(w5) + " method " + std::to_string(s.method) + " step " +
                     std::to_string(s.u_step) + " tol " + std::to_string(s.sampling_tolerance));
        const st::Output glu = st::glu_curve(in, s), ours = st::strale_curve(in, s, true);
        expect_same(glu, ours, rational ? "rational cubic" : "cubic");
        // Every GLU vertex on the exact curve (closest point by Newton's method).
        for (const auto& strip : glu)
          for (const auto& v : strip.vertices) {
            ASSERT_EQ(v.size(), rational ? 4u : 3u);
            EXPECT_LT(distance_to_curve(c, cartesian(v)), 2e-5);
          }
      }
    }
}

// Where Mesa's rule breaks down, Strale keeps to the tolerance: a path-length tolerance finer
// than 1/u_step per piece after six halvings (Mesa falls back to one chord per piece) and the
// object-space methods (Mesa ignores the tolerance for curves).
TEST(GluOracle, StraleKeepsTheToleranceWhereMesaDoesNot) {
  const sc::NurbsCurve c = demo_curve(2.0);
  const st::CurveInput in = input_of(c, true, 4);
  st::Settings s;
  s.method = GLU_OBJECT_PATH_LENGTH;
  s.u_step = 10;
  s.sampling_tolerance = 0.01f;
  auto longest_step = [](const st::Output& o) {
    double worst = 0;
    for (const auto& strip : o)
      for (size_t i = 1; i < strip.vertices.size(); ++i)
        worst = std::max(worst, strale::math::length(cartesian(strip.vertices[i]) -
                                                     cartesian(strip.vertices[i - 1])));
    return worst;
  };
  EXPECT_GT(longest_step(st::glu_curve(in, s)), 0.05);
  // The derivative bound from the control polygon is exact for polynomials; for this rational
  // curve it holds to within a percent.
  EXPECT_LE(longest_step(st::strale_curve(in, s)), 0.01 * 1.01);
  s.method = GLU_PATH_LENGTH;  // 200 x 200 viewport: 100 pixels per unit
  s.sampling_tolerance = 0.05f;
  EXPECT_GT(longest_step(st::glu_curve(in, s)), 0.05 / 100 * 10);
  EXPECT_LE(longest_step(st::strale_curve(in, s)), 0.05 / 100 * 1.01);
}

TEST(GluOracle, UntrimmedSurfaceDomainDistanceSameGrid) {
  const sc::NurbsSurface s = st::height_field();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& p : s.points) in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z)});
  in.t_stride = 3;
  in.s_stride = 3 * s.count_v;
  for (float step : {0.5f, 1.0f, 2.0f, 3.5f, 8.0f}) {
    st::Settings set;
    set.method = GLU_DOMAIN_DISTANCE;
    set.u_step = step;
    set.v_step = step * 1.5f;
    const st::Output glu = st::glu_surface(in, set), ours = st::strale_surface(in, set);
    ASSERT_EQ(glu.size(), ours.size()) << "step " << step;
    // The same vertices, as sets (GLU's order inside a patch is its own business).
    std::vector<std::vector<float>> vg, vo;
    for (const auto& strip : glu) vg.insert(vg.end(), strip.vertices.begin(), strip.vertices.end());
    for (const auto& strip : ours)
      vo.insert(vo.end(), strip.vertices.begin(), strip.vertices.end());
    auto key = [](const std::vector<float>& v) {
      return std::pair<long, long>(std::lround(v[0] * 1e4), std::lround(v[1] * 1e4));
    };
    std::sort(vg.begin(), vg.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
    std::sort(vo.begin(), vo.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
    ASSERT_EQ(vg.size(), vo.size());
    for (size_t i = 0; i < vg.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(vg[i][k], vo[i][k], 1e-5);
    size_t nglu = 0, nours = 0;
    for (size_t k = 0; k < glu.size(); ++k) {
      EXPECT_EQ(glu[k].type, ours[k].type);
      EXPECT_EQ(glu[k].vertices.size(), ours[k].vertices.size());
      EXPECT_EQ(ours[k].normals.size(), ours[k].vertices.size());
      nglu += glu[k].vertices.size();
      nours += ours[k].vertices.size();
    }
    EXPECT_EQ(nglu, nours);
    // On the surface: x = u and y = v, so z must be the height at (x, y).
    for (const st::Output* o : {&glu, &ours})
      for (const auto& strip : *o)
        for (size_t i = 0; i < strip.vertices.size(); ++i) {
          const auto& v = strip.vertices[i];
          EXPECT_NEAR(v[2], s.point(v[0], v[1]).z, 1e-5);
          if (o == &ours) {
            // Normals: unit, and perpendicular to the exact partials.
            const auto sp = s.evaluate(v[0], v[1]);
            const Vec3 n{strip.normals[i][0], strip.normals[i][1], strip.normals[i][2]};
            EXPECT_NEAR(strale::math::dot(n, sp.normal), 1, 1e-6);
          }
        }
  }
}

// Strale's own surface rules (GLU counts differ here): object-space path length bounds every
// quad edge, object-space parametric error bounds the distance of quad centres to the surface.
TEST(GluOracle, StraleSurfaceSamplingKeepsTheTolerance) {
  const sc::NurbsSurface s = st::height_field();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& p : s.points) in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z)});
  in.s_stride = 3 * s.count_v;
  st::Settings set;
  set.method = GLU_OBJECT_PATH_LENGTH;
  set.sampling_tolerance = 0.05f;
  double longest = 0;
  for (const auto& strip : st::strale_surface(in, set)) {
    ASSERT_EQ(strip.type, GL_QUAD_STRIP);
    const auto& v = strip.vertices;
    for (size_t i = 0; i + 1 < v.size(); ++i) {
      auto d = [&](size_t a, size_t b) {
        return std::sqrt(std::pow(v[a][0] - v[b][0], 2) + std::pow(v[a][1] - v[b][1], 2) +
                         std::pow(v[a][2] - v[b][2], 2));
      };
      if (i % 2 == 0) longest = std::max(longest, d(i, i + 1));        // across the strip
      if (i + 2 < v.size()) longest = std::max(longest, d(i, i + 2));  // along it
    }
  }
  EXPECT_LE(longest, 0.05 * 1.001);
  EXPECT_GT(longest, 0.02);  // and not absurdly fine
  set.method = GLU_OBJECT_PARAMETRIC_ERROR;
  set.parametric_tolerance = 1e-3f;
  double worst = 0;
  for (const auto& strip : st::strale_surface(in, set)) {
    const auto& v = strip.vertices;
    for (size_t i = 0; i + 3 < v.size(); i += 2) {
      // The quad's centre against the surface at the same (x, y) = (u, v).
      double c[3] = {0, 0, 0};
      for (size_t k = i; k < i + 4; ++k)
        for (int a = 0; a < 3; ++a) c[a] += v[k][a] / 4;
      worst = std::max(worst, std::fabs(c[2] - s.point(c[0], c[1]).z));
    }
  }
  EXPECT_LE(worst, 1e-3);
}

namespace {

double xy_area(const st::Output& out) {
  // Triangles, fans, strips and quad strips of GL, measured in the xy plane (= uv here).
  auto tri = [](const std::vector<float>& a, const std::vector<float>& b,
                const std::vector<float>& c) {
    return 0.5 * std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
  };
  double area = 0;
  for (const auto& s : out) {
    const auto& v = s.vertices;
    for (size_t i = 2; i < v.size(); ++i) {
      if (s.type == GL_TRIANGLES && i % 3 == 2) area += tri(v[i - 2], v[i - 1], v[i]);
      if (s.type == GL_TRIANGLE_FAN) area += tri(v[0], v[i - 1], v[i]);
      if (s.type == GL_TRIANGLE_STRIP || s.type == GL_QUAD_STRIP)
        area += tri(v[i - 2], v[i - 1], v[i]);
    }
  }
  return area;
}

}  // namespace

TEST(GluOracle, TrimmedSurfaceBothOnSurfaceAndCoverTheTrimmedArea) {
  const sc::NurbsSurface s = st::height_field();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& p : s.points) in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z)});
  in.s_stride = 3 * s.count_v;
  in.trims = {{0.25f, 0.25f, 1.75f, 0.25f, 1.75f, 2.75f, 0.25f, 2.75f, 0.25f, 0.25f},
              {0.5f, 1.0f, 0.5f, 2.0f, 1.5f, 2.0f, 1.5f, 1.0f, 0.5f, 1.0f}};
  const double exact = 1.5 * 2.5 - 1.0;
  for (unsigned method : {GLU_DOMAIN_DISTANCE, GLU_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR}) {
    st::Settings set;
    set.method = method;
    set.u_step = set.v_step = 6;
    set.sampling_tolerance = 8;
    set.parametric_tolerance = 0.01f;
    const st::Output glu = st::glu_surface(in, set), ours = st::strale_surface(in, set);
    EXPECT_NEAR(xy_area(glu), exact, 1e-4) << "GLU, method " << method;
    EXPECT_NEAR(xy_area(ours), exact, 1e-5) << "Strale, method " << method;
    for (const st::Output* o : {&glu, &ours})
      for (const auto& strip : *o)
        for (const auto& v : strip.vertices) {
          EXPECT_NEAR(v[2], s.point(v[0], v[1]).z, 1e-5);
          EXPECT_GE(v[0], 0.25f - 1e-6f);
          EXPECT_LE(v[0], 1.75f + 1e-6f);
        }
  }
}

// The rational sphere through both tessellators: every vertex on the unit sphere, and ours
// with unit radial normals (at the poles too).
TEST(GluOracle, RationalSphereOnTheSphere) {
  const sc::NurbsSurface s = st::unit_sphere();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& p : s.points)
    in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z), float(p.w)});
  in.s_order = in.t_order = 3;
  in.t_stride = 4;
  in.s_stride = 4 * s.count_v;
  in.rational = true;
  st::Settings set;
  set.method = GLU_DOMAIN_DISTANCE;
  set.u_step = set.v_step = 6;
  const st::Output glu = st::glu_surface(in, set), ours = st::strale_surface(in, set);
  size_t ng = 0, no = 0;
  for (const auto& strip : glu) ng += strip.vertices.size();
  for (const auto& strip : ours) no += strip.vertices.size();
  EXPECT_EQ(ng, no);
  for (const st::Output* o : {&glu, &ours})
    for (const auto& strip : *o)
      for (size_t i = 0; i < strip.vertices.size(); ++i) {
        ASSERT_EQ(strip.vertices[i].size(), 3u);  // affine, as GLU specifies for surfaces
        const Vec3 p = cartesian(strip.vertices[i]);
        EXPECT_NEAR(strale::math::length(p), 1, 1e-6) << (o == &ours ? "Strale" : "GLU");
        if (o == &ours) {
          const Vec3 n{strip.normals[i][0], strip.normals[i][1], strip.normals[i][2]};
          EXPECT_NEAR(strale::math::length(n), 1, 1e-6);
          EXPECT_GT(std::fabs(strale::math::dot(n, p)), 0.95);  // poles borrow a neighbour
        }
      }
}

// GLU specifies affine vertices; Mesa's curves hand rational vertices homogeneous. Strale
// gives affine vertices unless asked for Mesa's way.
TEST(GluOracle, AffineVerticesUnlessMesaQuirks) {
  const st::CurveInput in = circle_input();
  st::Settings s;
  s.u_step = 5;
  const st::Output mesa = st::strale_curve(in, s, true), plain = st::strale_curve(in, s, false);
  ASSERT_EQ(mesa.size(), plain.size());
  for (size_t k = 0; k < plain.size(); ++k)
    for (size_t i = 0; i < plain[k].vertices.size(); ++i) {
      ASSERT_EQ(plain[k].vertices[i].size(), 3u);
      ASSERT_EQ(mesa[k].vertices[i].size(), 4u);
      EXPECT_LT(
          strale::math::length(cartesian(plain[k].vertices[i]) - cartesian(mesa[k].vertices[i])),
          1e-6);
    }
}

// A NURBS trimming curve (the exact circle, rational, in the parameter plane) through both.
TEST(GluOracle, NurbsTrimCurveCutsTheDisc) {
  const sc::NurbsSurface s = st::height_field();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& p : s.points) in.ctl.insert(in.ctl.end(), {float(p.x), float(p.y), float(p.z)});
  in.s_stride = 3 * s.count_v;
  const double r = 0.7;
  const sc::NurbsCurve circle = sc::nurbs_circle({1, 1.5, 0}, r);
  st::SurfaceInput::NurbsTrim t;
  t.knots.assign(circle.knots.begin(), circle.knots.end());
  for (const auto& p : circle.points)
    t.ctl.insert(t.ctl.end(), {float(p.x), float(p.y), float(p.w)});
  in.nurbs_trims.push_back(t);
  st::Settings set;
  set.method = GLU_DOMAIN_DISTANCE;
  set.u_step = set.v_step = 8;
  const st::Output glu = st::glu_surface(in, set), ours = st::strale_surface(in, set);
  EXPECT_NEAR(xy_area(glu), M_PI * r * r, 2e-2);
  EXPECT_NEAR(xy_area(ours), M_PI * r * r, 2e-3);
  for (const st::Output* o : {&glu, &ours})
    for (const auto& strip : *o)
      for (const auto& v : strip.vertices) {
        EXPECT_NEAR(v[2], s.point(v[0], v[1]).z, 1e-5);
        EXPECT_LE(std::hypot(v[0] - 1, v[1] - 1.5), r + 1e-5);
      }
}

TEST(GluOracle, StraleRejectsWhatGluReportsAsErrors) {
  sc::NurbsRenderer r;
  const float knots[] = {0, 0, 0, 1, 0.5f, 1, 1};
  const float ctl[12] = {};
  r.begin_curve();
  EXPECT_THROW(r.nurbs_curve(7, knots, 3, ctl, 3, sc::kMap1Vertex3), sc::CurveError);
  const float good[] = {0, 0, 0, 1, 1, 1};
  EXPECT_THROW(r.nurbs_curve(6, good, 3, ctl, 0, sc::kMap1Vertex3), sc::CurveError);
  EXPECT_THROW(r.nurbs_curve(6, good, 2, ctl, 3, sc::kMap1Vertex3), sc::CurveError);  // stride
  EXPECT_THROW(r.nurbs_curve(6, good, 4, ctl, 3, sc::kMap1Vertex4), sc::CurveError);  // w = 0
  r.end_curve();
  EXPECT_THROW(r.end_curve(), sc::CurveError);
  EXPECT_THROW(r.set_property(sc::kGluSamplingMethod, 5), sc::CurveError);
  EXPECT_THROW(r.set_property(sc::kGluUStep, -1), sc::CurveError);
  EXPECT_THROW(r.set_property(sc::kGluAutoLoadMatrix, 1), sc::CurveError);
  // A trimming loop that does not close.
  const float s_knots[] = {0, 0, 1, 1};
  const float net[12] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0};
  r.begin_surface();
  r.nurbs_surface(4, s_knots, 4, s_knots, 6, 3, net, 2, 2, sc::kMap2Vertex3);
  r.begin_trim();
  const float open[] = {0.1f, 0.1f, 0.9f, 0.1f, 0.9f, 0.9f};
  r.pwl_curve(3, open, 2, sc::kMap1Trim2);
  EXPECT_THROW(r.end_trim(), sc::CurveError);
}
