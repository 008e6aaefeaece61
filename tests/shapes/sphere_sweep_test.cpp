// sphere_sweep: two equal spheres make a capsule, two unequal ones a sphere-capped cone (hits at
// known t), B-spline and Catmull-Rom segments pass where their formulas say, and random rays
// against a brute-force union of densely sampled balls.
#include "shapes/sphere_sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oracle.h"

namespace strale::shapes {
namespace {

std::vector<Hit> sorted_hits(const Shape& s, const Ray& r) {
  std::vector<Hit> all;
  s.intersect_all(r, kMinT, all);
  std::sort(all.begin(), all.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  return all;
}

TEST(SphereSweep, CapsuleAndCone) {
  SphereSweep capsule(sweep_segments(SweepKind::Linear, {{0, 0, 0}, {2, 0, 0}}, {0.5, 0.5}), 1e-6);
  auto all = sorted_hits(capsule, {{-5, 0, 0}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 4.5, 1e-6);
  EXPECT_NEAR(all[0].normal.x, -1, 1e-6);
  EXPECT_NEAR(all[1].t, 7.5, 1e-6);
  Hit h;
  ASSERT_TRUE(capsule.intersect({{1, 5, 0}, {0, -2, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 2.25, 1e-6);
  EXPECT_NEAR(h.normal.y, 1, 1e-6);
  EXPECT_TRUE(capsule.inside({1, 0.4, 0}));
  EXPECT_FALSE(capsule.inside({1, 0.6, 0}));
  // Radii 1 and 0.5, 3 apart: the tangent cone's half-angle has sin = 0.5 / 3; a point beside
  // the axis at distance 1 from the line of the cone is on it.
  SphereSweep cone(sweep_segments(SweepKind::Linear, {{0, 0, 0}, {3, 0, 0}}, {1, 0.5}), 1e-6);
  const double sin_a = 0.5 / 3, cos_a = std::sqrt(1 - sin_a * sin_a);
  // The tangent point on the first sphere, turned towards +y.
  Vec3 tp{sin_a, cos_a, 0};
  EXPECT_NEAR(cone.distance(tp), 0, 1e-9);
  Vec3 mid = tp + Vec3(cos_a, -sin_a, 0) * 1.5;  // along the cone's surface line
  EXPECT_NEAR(cone.distance(mid), 0, 1e-9);
  Vec3 n;
  cone.distance(mid + tp * 0.1, &n);
  EXPECT_NEAR(dot(n, tp), 1, 1e-9);
  ASSERT_TRUE(cone.intersect({mid + Vec3(0, 5, 0), {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 5, 1e-6);
}

TEST(SphereSweep, SplineSegmentsFollowTheirFormulas) {
  std::vector<Vec3> c = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
  std::vector<double> r = {0.1, 0.2, 0.3, 0.4};
  auto cr = sweep_segments(SweepKind::Cubic, c, r);
  ASSERT_EQ(cr.size(), 1u);
  EXPECT_NEAR(length(cr[0].c[0] - c[1]), 0, 1e-12);  // Catmull-Rom: from c1 to c2
  Vec3 end = cr[0].c[0] + cr[0].c[1] + cr[0].c[2] + cr[0].c[3];
  EXPECT_NEAR(length(end - c[2]), 0, 1e-12);
  EXPECT_NEAR(cr[0].r[0] + cr[0].r[1] + cr[0].r[2] + cr[0].r[3], 0.3, 1e-12);
  auto bs = sweep_segments(SweepKind::BSpline, c, r);
  ASSERT_EQ(bs.size(), 1u);
  Vec3 start = (c[0] + c[1] * 4 + c[2]) / 6;  // the B-spline starts at the weighted average
  EXPECT_NEAR(length(bs[0].c[0] - start), 0, 1e-12);
  EXPECT_NEAR(bs[0].r[0], (0.1 + 0.8 + 0.3) / 6, 1e-12);
  // The ball at the segment's start is on the surface's inside.
  SphereSweep s(bs, 1e-6);
  EXPECT_TRUE(s.inside(start + Vec3(0, 0, 0.19)));
}

TEST(SphereSweep, RandomRaysAgainstBruteForce) {
  std::vector<Vec3> c = {{-1.5, 0, 0}, {-1, 0.8, 0.3}, {0, 0, -0.4}, {1, 0.6, 0.5}, {1.8, -0.3, 0}};
  std::vector<double> r = {0.3, 0.5, 0.25, 0.45, 0.3};
  test::Lcg rng;
  for (SweepKind kind : {SweepKind::Linear, SweepKind::Cubic, SweepKind::BSpline}) {
    auto segs = sweep_segments(kind, c, r);
    SphereSweep s(segs, 1e-7);
    auto brute = [&](const Vec3& p) {
      double best = 1e30;
      for (const SweepSegment& g : segs)
        for (int i = 0; i <= 1000; ++i) {
          double u = i / 1000.0;
          Vec3 cc = g.c[0] + (g.c[1] + (g.c[2] + g.c[3] * u) * u) * u;
          double rr = g.r[0] + (g.r[1] + (g.r[2] + g.r[3] * u) * u) * u;
          best = std::min(best, length(p - cc) - rr);
        }
      return best;
    };
    int total = 0;
    for (int i = 0; i < 40; ++i) {
      Vec3 o = rng.vec(-3, 3), target = rng.vec(-1, 1);
      target.x *= 1.5;
      Ray ray{o, normalize(target - o)};
      std::vector<double> want = test::sign_changes(brute, ray, kMinT, 8, 4e-2);
      auto got = sorted_hits(s, ray);
      ASSERT_EQ(got.size(), want.size()) << int(kind) << " ray " << i;
      for (size_t k = 0; k < got.size(); ++k) {
        // The brute force's own error: its balls are 1/1000 apart along the segment.
        EXPECT_NEAR(got[k].t, want[k], 2e-3) << int(kind) << " ray " << i;
        EXPECT_NEAR(s.distance(ray.at(got[k].t)), 0, 1e-6);
      }
      EXPECT_EQ(got.size() % 2 == 1, s.inside(o));
      total += int(got.size());
    }
    EXPECT_GT(total, 20);
  }
}

}  // namespace
}  // namespace strale::shapes
