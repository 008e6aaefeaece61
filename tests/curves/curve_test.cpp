// NURBS curves: the exact circle, derivatives, and operations that must not move the curve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/curves/bezier.h"
#include "geometry/curves/conics.h"
#include "geometry/curves/curve_ops.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"
#include "geometry/curves/nurbs_curve.h"

namespace sc = strale::curves;
using strale::math::Vec3;
using strale::math::Vec4;

namespace {

// A cubic NURBS with uneven knots, a repeated interior knot and uneven weights, in 3D.
sc::NurbsCurve test_curve() {
  std::vector<Vec3> p = {{0, 0, 0},  {1, 2, 0.5}, {3, 3, -1}, {4, 0, 0}, {5, -2, 2},
                         {7, -1, 1}, {8, 2, 0},   {9, 3, 3},  {11, 0, 1}};
  std::vector<double> w = {1, 0.5, 2, 1, 3, 0.7, 1, 1.5, 1};
  return sc::NurbsCurve::make(3, {0, 0, 0, 0, 0.5, 1.5, 1.5, 2, 3.25, 4, 4, 4, 4}, p, w);
}

double max_deviation(const sc::NurbsCurve& a, const sc::NurbsCurve& b, int samples = 2001) {
  const auto [u0, u1] = a.domain();
  double worst = 0;
  for (int i = 0; i < samples; ++i) {
    const double u = u0 + (u1 - u0) * i / (samples - 1);
    worst = std::max(worst, strale::math::length(a.point(u) - b.point(u)));
  }
  return worst;
}

std::string error_of(auto f) {
  try {
    f();
  } catch (const sc::CurveError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Circle, RadiusErrorBelow1e12Over100000Samples) {
  const sc::NurbsCurve c = sc::nurbs_circle();
  ASSERT_EQ(c.size(), 9);
  EXPECT_EQ(c.knots, (std::vector<double>{0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}));
  EXPECT_DOUBLE_EQ(c.weight(1), 1 / std::sqrt(2.0));
  double worst = 0;
  const sc::CurveSampler fast(c);
  double worst_fast = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = 4.0 * i / 99999;
    worst = std::max(worst, std::fabs(strale::math::length(c.point(u)) - 1));
    worst_fast = std::max(worst_fast, std::fabs(strale::math::length(fast.point(u)) - 1));
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_fast, 1e-12);
  // Each unit of parameter is a quarter turn.
  EXPECT_NEAR(c.point(1).x, 0, 1e-15);
  EXPECT_NEAR(c.point(1).y, 1, 1e-15);
  EXPECT_NEAR(c.point(2).x, -1, 1e-15);
}

TEST(Circle, ClampedCubicThroughTwelvePointsLiesInside) {
  // The notes' contrast: 13 points on the unit circle (the first repeated) as a clamped cubic.
  std::vector<Vec3> p;
  for (int i = 0; i <= 12; ++i) p.push_back({std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 0});
  const auto c = sc::NurbsCurve::make(3, sc::clamped_knots(13, 3), p);
  double rmax = 0;
  for (int i = 1; i < 999; ++i)
    rmax = std::max(rmax, strale::math::length(c.point(10.0 * i / 999)));
  EXPECT_LT(rmax, 1.0);  // inside the circle
  // "Spiky" at the closing point: the tangents at the two ends are not parallel.
  const Vec3 t0 = strale::math::normalize(c.tangent(0)),
             t1 = strale::math::normalize(c.tangent(10));
  EXPECT_LT(strale::math::dot(t0, t1), 0.99);
}

TEST(Conics, ArcsAreExact) {
  // w = cos(half angle) gives a circular arc; here a 120 degree arc of radius 2.
  const double half = M_PI / 3;
  const Vec3 p0{2 * std::cos(-half), 2 * std::sin(-half), 0}, p2{p0.x, -p0.y, 0};
  const Vec3 p1{2 / std::cos(half), 0, 0};
  const auto arc = sc::conic_arc(p0, p1, p2, std::cos(half));
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(strale::math::length(arc.point(i / 100.0)), 2, 1e-14);
  const auto e = sc::nurbs_ellipse({1, 2, 0}, 3, 0.5);
  for (int i = 0; i <= 100; ++i) {
    const Vec3 q = e.point(4.0 * i / 100) - Vec3{1, 2, 0};
    EXPECT_NEAR(q.x * q.x / 9 + q.y * q.y / 0.25, 1, 1e-13);
  }
}

TEST(Curve, DerivativesEqualFiniteDifferences) {
  const auto c = test_curve();
  for (double u : {0.1, 0.7, 1.0, 1.7, 2.5, 3.9}) {
    Vec3 d[4], dm[4], dp[4];
    const double h = 1e-5;
    c.derivatives(u, 3, d);
    c.derivatives(u - h, 3, dm);
    c.derivatives(u + h, 3, dp);
    EXPECT_NEAR(strale::math::length(d[0] - c.point(u)), 0, 1e-13);
    for (int k = 1; k <= 3; ++k) {
      const Vec3 fd = (dp[k - 1] - dm[k - 1]) / (2 * h);
      EXPECT_NEAR(strale::math::length(d[k] - fd), 0, 1e-4 * (1 + strale::math::length(d[k])))
          << "u=" << u << " k=" << k;
    }
  }
}

TEST(Curve, DeBoorMatchesTheBasisSum) {
  for (const sc::NurbsCurve& c : {test_curve(), sc::nurbs_circle()}) {
    const auto [a, b] = c.domain();
    for (int i = 0; i <= 400; ++i) {
      const double u = a + (b - a) * i / 400;
      EXPECT_LT(strale::math::length(sc::de_boor(c, u).project() - c.point(u)), 1e-13);
    }
  }
}

TEST(Curve, SamplerMatchesDirectEvaluation) {
  const auto c = test_curve();
  const sc::CurveSampler s(c);
  std::vector<Vec3> pts(1001);
  s.sample_uniform(1001, pts.data());
  for (int i = 0; i <= 1000; ++i) {
    const double u = 4.0 * i / 1000;
    EXPECT_NEAR(strale::math::length(pts[i] - c.point(u)), 0, 1e-12);
    EXPECT_NEAR(strale::math::length(s.point(u) - c.point(u)), 0, 1e-12);
  }
}

TEST(Curve, KnotInsertionAndRefinementChangeNoPoint) {
  const auto c = test_curve();
  for (double u : {0.1, 0.25, 0.5, 1.5, 3.9}) {
    const auto r = sc::insert_knot(c, u, 2);
    EXPECT_EQ(r.size(), c.size() + 2);
    r.validate();
    EXPECT_LT(max_deviation(c, r), 1e-13) << "u=" << u;
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(0, 4);
  std::vector<double> extra;
  for (int i = 0; i < 40; ++i) extra.push_back(d(rng));
  const auto r = sc::refine_knots(c, extra);
  EXPECT_EQ(r.size(), c.size() + 40);
  EXPECT_LT(max_deviation(c, r), 1e-12);
  EXPECT_NE(error_of([&] { sc::insert_knot(c, 4.0); }), "no error");  // the domain end
  EXPECT_NE(error_of([&] { sc::insert_knot(c, 0.0); }).find("multiplicity"), std::string::npos);
  EXPECT_NE(error_of([&] { sc::insert_knot(c, 1.5, 3); }).find("multiplicity"), std::string::npos);
}

TEST(Curve, DegreeElevationChangesNoPoint) {
  const auto c = test_curve();
  for (int t : {1, 2, 3}) {
    const auto e = sc::elevate_degree(c, t);
    EXPECT_EQ(e.degree, c.degree + t);
    EXPECT_LT(max_deviation(c, e), 1e-11) << "t=" << t;
    // Multiplicities rise by t: the knot at 1.5 (twice) appears 2 + t times.
    EXPECT_EQ(sc::knot_multiplicity(e.knots, 1.5), 2 + t);
    EXPECT_EQ(sc::knot_multiplicity(e.knots, 0.5), 1 + t);
  }
  // The circle raised to degree 3 is still the circle.
  const auto circle3 = sc::elevate_degree(sc::nurbs_circle(), 1);
  for (int i = 0; i <= 1000; ++i)
    EXPECT_NEAR(strale::math::length(circle3.point(4.0 * i / 1000)), 1, 1e-12);
}

TEST(Curve, SplittingKeepsBothHalves) {
  const auto c = test_curve();
  for (double u : {0.3, 1.5, 2.0, 3.7}) {
    const auto [l, r] = sc::split(c, u);
    EXPECT_DOUBLE_EQ(l.domain().second, u);
    EXPECT_DOUBLE_EQ(r.domain().first, u);
    for (int i = 0; i <= 200; ++i) {
      const double a = l.domain().first + (u - l.domain().first) * i / 200;
      const double b = u + (r.domain().second - u) * i / 200;
      EXPECT_LT(strale::math::length(l.point(a) - c.point(a)), 1e-12);
      EXPECT_LT(strale::math::length(r.point(b) - c.point(b)), 1e-12);
    }
  }
  EXPECT_NE(error_of([&] { sc::split(c, 0.0); }), "no error");
}

TEST(Curve, BezierDecompositionReproducesEverySpan) {
  for (const sc::NurbsCurve& c :
       {test_curve(), sc::nurbs_circle(),
        sc::NurbsCurve::make(
            3, sc::uniform_knots(7, 3),
            std::vector<Vec3>{
                {0, 0, 0}, {1, 1, 0}, {2, 0, 1}, {3, 2, 0}, {4, 0, 0}, {5, 1, 1}, {6, 0, 0}})}) {
    const auto segs = sc::to_bezier(c);
    const auto bps = sc::breakpoints(c.knots, c.degree, c.size());
    ASSERT_EQ(segs.size() + 1, bps.size());
    for (const auto& s : segs) {
      ASSERT_EQ(static_cast<int>(s.points.size()), c.degree + 1);
      // Rational de Casteljau on the homogeneous points.
      for (int i = 0; i <= 50; ++i) {
        const double t = i / 50.0;
        std::vector<Vec4> h = s.points;
        for (size_t n = h.size(); n > 1; --n)
          for (size_t k = 0; k + 1 < n; ++k) h[k] = h[k] * (1 - t) + h[k + 1] * t;
        const Vec3 want = c.point(s.u0 + (s.u1 - s.u0) * t);
        EXPECT_LT(strale::math::length(h[0].project() - want), 1e-12);
      }
    }
  }
}

TEST(Bezier, DeCasteljauMatchesBernsteinAndSubdivides) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 3, 0}, {4, 3, 1}, {5, 0, 0}};
  for (double t : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    const double s = 1 - t;
    const Vec3 want =
        p[0] * (s * s * s) + p[1] * (3 * s * s * t) + p[2] * (3 * s * t * t) + p[3] * (t * t * t);
    EXPECT_LT(strale::math::length(sc::de_casteljau(p, t) - want), 1e-14);
  }
  const auto levels = sc::de_casteljau_levels(p, 0.5);
  ASSERT_EQ(levels.size(), 4u);
  EXPECT_EQ(levels[1][0], (p[0] + p[1]) * 0.5);  // the notes' a
  const auto [l, r] = sc::bezier_subdivide(p, 0.3);
  for (double t : {0.0, 0.4, 1.0}) {
    EXPECT_LT(strale::math::length(sc::de_casteljau(l, t) - sc::de_casteljau(p, 0.3 * t)), 1e-14);
    EXPECT_LT(strale::math::length(sc::de_casteljau(r, t) - sc::de_casteljau(p, 0.3 + 0.7 * t)),
              1e-14);
  }
}

TEST(Curve, BadInputIsRejectedWithReasons) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
  auto make = [&](int degree, std::vector<double> knots, std::vector<double> w = {}) {
    return error_of([&] { sc::NurbsCurve::make(degree, knots, p, w); });
  };
  EXPECT_NE(make(2, {0, 0, 0, 2, 1, 1, 1}).find("not non-decreasing"), std::string::npos);
  EXPECT_NE(make(2, {0, 0, 0, 1, 1, 1}).find("knot count 6 != points + order"), std::string::npos);
  EXPECT_NE(make(-1, {0, 0, 0}).find("order < 1"), std::string::npos);
  EXPECT_NE(make(2, {0, 0, 0, 0.5, 1, 1, 1}, {1, 0, 1, 1}).find("weight 1"), std::string::npos);
  EXPECT_NE(make(2, {0, 0, 0, 0.5, 1, 1, 1}, {1, 1, -2, 1}).find("weight 2"), std::string::npos);
  EXPECT_NE(make(2, {0, 0, 0, 0.5, 1, 1, 1}, {1, 1, NAN, 1}).find("not finite"), std::string::npos);
  EXPECT_NE(make(4, {0, 0, 0, 0, 0, 1, 1, 1, 1}).find("too few control points"), std::string::npos);
  const std::vector<Vec3> bad = {{0, 0, 0}, {NAN, 1, 0}, {2, 0, 0}};
  EXPECT_NE(error_of([&] {
              sc::NurbsCurve::make(2, {0, 0, 0, 1, 1, 1}, bad);
            }).find("control point 1 is not finite"),
            std::string::npos);
  EXPECT_EQ(make(2, {0, 0, 0, 0.5, 1, 1, 1}), "no error");
}
