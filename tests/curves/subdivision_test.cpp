// Subdivision curves against the B-splines they are supposed to converge to.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"
#include "geometry/curves/nurbs_curve.h"
#include "geometry/curves/subdivision.h"

namespace sc = strale::curves;
using strale::math::Vec3;

namespace {

const std::vector<Vec3> kPolygon = {{0, 0, 0},  {4, 1, 0},  {6, 5, 0}, {3, 8, 0},
                                    {-1, 6, 0}, {-3, 3, 0}, {-2, 1, 0}};

// The closed uniform B-spline of degree p of a polygon: points wrapped p times, knots 0..,
// domain [p, p + n]. Control point i is centred at parameter i + (p + 1) / 2.
sc::NurbsCurve closed_bspline(const std::vector<Vec3>& poly, int p) {
  std::vector<Vec3> pts = poly;
  for (int i = 0; i < p; ++i) pts.push_back(poly[i]);
  return sc::NurbsCurve::make(p, sc::uniform_knots(static_cast<int>(pts.size()), p), pts);
}

double wrap(double t, double a, double n) {
  t = std::fmod(t - a, n);
  return (t < 0 ? t + n : t) + a;
}

// Largest distance from the limit positions (P_{k-1} + 4 P_k + P_{k+1}) / 6 of the level-K
// midpoint polygon to the cubic B-spline at the parameter of P_k.
double midpoint_limit_error(double m, int levels) {
  const auto spline = closed_bspline(kPolygon, 3);
  sc::SubdivisionOptions o{sc::Scheme::Midpoint, levels, true, m};
  const auto q = sc::subdivide(kPolygon, o);
  const double n = static_cast<double>(kPolygon.size()), h = std::ldexp(1.0, -levels);
  const long size = static_cast<long>(q.size());
  double worst = 0;
  for (long k = 0; k < size; ++k) {
    const Vec3 limit = (q[(k + size - 1) % size] + q[k] * 4 + q[(k + 1) % size]) / 6;
    const double t = wrap(2 + k * h, 3, n);
    worst = std::max(worst, strale::math::length(limit - spline.point(t)));
  }
  return worst;
}

// Largest distance from the points of a polyline to the cubic B-spline (point-to-chord
// distance against a dense sampling of the spline).
double distance_to_spline(const std::vector<Vec3>& pts, const sc::NurbsCurve& spline) {
  const auto [a, b] = spline.domain();
  const int n = 4000;
  std::vector<Vec3> s(n + 1);
  for (int i = 0; i <= n; ++i) s[i] = spline.point(a + (b - a) * i / n);
  double worst = 0;
  for (const Vec3& p : pts) {
    double best = 1e300;
    for (int i = 0; i < n; ++i) {
      const Vec3 d = s[i + 1] - s[i];
      const double t =
          std::clamp(strale::math::dot(p - s[i], d) / strale::math::dot(d, d), 0.0, 1.0);
      best = std::min(best, strale::math::length(p - (s[i] + d * t)));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

// The notes say M = 6 gives the cubic B-spline. It is M = 8: the cubic's own subdivision rule
// is (P_{i-1} + 6 P_i + P_{i+1}) / 8, and only then do the iterates' limit points lie on the
// spline. M = 6 applies the spline's limit-position mask instead, which is a different scheme.
TEST(Midpoint, OnlyMEightGivesTheUniformCubicBSpline) {
  for (int levels : {1, 3, 6}) EXPECT_LT(midpoint_limit_error(8, levels), 1e-12);
  for (double m : {4.0, 5.0, 6.0, 7.0, 9.0, 10.0, 12.0})
    EXPECT_GT(midpoint_limit_error(m, 6), 1e-2) << "M=" << m;
}

TEST(Midpoint, MSixStaysAVisibleDistanceFromTheCubic) {
  const auto spline = closed_bspline(kPolygon, 3);
  sc::SubdivisionOptions o{sc::Scheme::Midpoint, 7, true, 6};
  const double d6 = distance_to_spline(sc::subdivide(kPolygon, o), spline);
  o.m = 8;
  const double d8 = distance_to_spline(sc::subdivide(kPolygon, o), spline);
  // The polygon is about 9 units across; M = 8 converges, M = 6 settles a fixed distance off
  // (docs/curves.md quotes the number printed here).
  EXPECT_LT(d8, 2e-3);
  EXPECT_GT(d6, 0.1);
  EXPECT_LT(d6, 1.0);
  o.iterations = 9;
  o.m = 6;
  const double d6_finer = distance_to_spline(sc::subdivide(kPolygon, o), spline);
  EXPECT_NEAR(d6_finer, d6, 0.05 * d6);  // it does not go away with more iterations
  std::printf("[ midpoint ] max distance to the cubic B-spline: M=6 %.4f, M=8 %.2e (size 9)\n",
              d6_finer, d8);
}

// Where the notes' claim comes from: one step with M = 6 puts every old point exactly onto the
// cubic B-spline of the polygon (its limit-position mask). The next step starts from the new
// polygon, whose spline is a different curve, so the iterates drift away from the first one.
TEST(Midpoint, OneStepOfMSixPutsTheOldPointsOnTheSpline) {
  const auto spline = closed_bspline(kPolygon, 3);
  const auto q = sc::subdivide(kPolygon, {sc::Scheme::Midpoint, 1, true, 6});
  for (size_t i = 0; i < kPolygon.size(); ++i)
    EXPECT_LT(strale::math::length(q[2 * i] - spline.point(wrap(2.0 + i, 3, 7))), 1e-13);
  // ... and the edge midpoints are not on it.
  EXPECT_GT(strale::math::length(q[1] - spline.point(wrap(2.5, 3, 7))), 1e-2);
}

// Open polylines with M = 8 keep their ends and converge to the uniform cubic B-spline of
// the polygon extended by the reflected points 2 P_0 - P_1 and 2 P_n - P_{n-1}.
TEST(Midpoint, OpenMEightIsTheCubicWithReflectedEnds) {
  const std::vector<Vec3> p(kPolygon.begin(), kPolygon.end() - 1);
  std::vector<Vec3> ext = {p[0] * 2 - p[1]};
  ext.insert(ext.end(), p.begin(), p.end());
  ext.push_back(p.back() * 2 - p[p.size() - 2]);
  const auto spline = sc::NurbsCurve::make(3, sc::uniform_knots(int(ext.size()), 3), ext);
  const int levels = 4;
  const auto q = sc::subdivide(p, {sc::Scheme::Midpoint, levels, false, 8});
  const double h = std::ldexp(1.0, -levels);
  for (size_t k = 0; k < q.size(); ++k) {
    const Vec3 before = k == 0 ? q[0] * 2 - q[1] : q[k - 1];
    const Vec3 after = k + 1 == q.size() ? q[k] * 2 - q[k - 1] : q[k + 1];
    const Vec3 limit = (before + q[k] * 4 + after) / 6;
    // Extended point j (original index j - 1) is centred at parameter j + 2.
    EXPECT_LT(strale::math::length(limit - spline.point(3 + k * h)), 1e-12) << k;
  }
}

TEST(Midpoint, OpenPolylinesKeepTheirEnds) {
  const std::vector<Vec3> p(kPolygon.begin(), kPolygon.end() - 1);
  for (double m : {6.0, 8.0}) {
    const auto q = sc::subdivide(p, {sc::Scheme::Midpoint, 5, false, m});
    EXPECT_EQ(q.front(), p.front());
    EXPECT_EQ(q.back(), p.back());
    EXPECT_EQ(q.size(), (p.size() - 1) * 32 + 1);
  }
}

TEST(Chaikin, ConvergesToTheQuadraticBSpline) {
  const auto spline = closed_bspline(kPolygon, 2);
  const double n = static_cast<double>(kPolygon.size());
  for (int levels : {1, 2, 5}) {
    const auto q = sc::subdivide(kPolygon, {sc::Scheme::Chaikin, levels, true});
    const double h = std::ldexp(1.0, -levels);
    const long size = static_cast<long>(q.size());
    ASSERT_EQ(size, static_cast<long>(kPolygon.size()) << levels);
    // The quadratic passes through every edge midpoint of every level.
    for (long k = 0; k < size; ++k) {
      const Vec3 mid = (q[k] + q[(k + 1) % size]) * 0.5;
      EXPECT_LT(strale::math::length(mid - spline.point(wrap(2 + k * h, 2, n))), 1e-12);
    }
  }
  const auto fine = sc::subdivide(kPolygon, {sc::Scheme::Chaikin, 8, true});
  EXPECT_LT(distance_to_spline(fine, spline), 1e-4);
}

TEST(FourPoint, KeepsEveryPointAndReproducesCubics) {
  for (bool closed : {false, true}) {
    const auto q = sc::subdivide(kPolygon, {sc::Scheme::FourPoint, 4, closed});
    for (size_t i = 0; i < kPolygon.size(); ++i) EXPECT_EQ(q[i * 16], kPolygon[i]);
  }
  std::vector<Vec3> cubic;
  auto f = [](double x) { return 0.5 * x * x * x - 2 * x * x + x - 3; };
  for (int i = 0; i < 10; ++i) cubic.push_back({double(i), f(i), 0});
  const auto q = sc::four_point_step(cubic, false);
  for (size_t k = 3; k + 3 < q.size(); k += 2) EXPECT_NEAR(q[k].y, f(q[k].x), 1e-12);
}

TEST(Subdivision, BadInput) {
  const std::vector<Vec3> one = {{0, 0, 0}};
  EXPECT_THROW(sc::subdivide(one, {}), sc::CurveError);
  const std::vector<Vec3> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(sc::subdivide(two, {sc::Scheme::Chaikin, 1, true}), sc::CurveError);
  EXPECT_THROW(sc::subdivide(two, {sc::Scheme::Chaikin, 40, false}), sc::CurveError);
  EXPECT_THROW(sc::subdivide(two, {sc::Scheme::Midpoint, 1, false, 0}), sc::CurveError);
  const std::vector<Vec3> nan = {{0, 0, 0}, {NAN, 0, 0}};
  EXPECT_THROW(sc::subdivide(nan, {}), sc::CurveError);
}
