// Blob: the closed-form surface of one component (radius * sqrt(1 - sqrt(threshold /
// strength))), cylinders with hemispherical ends, component transforms, negative strength, a
// sampling oracle over random rays, normals against the field's numerical gradient, inside
// tests and per-component materials.
#include "shapes/blob.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oracle.h"

namespace strale::shapes {
namespace {

using test::Lcg;
using test::sign_changes;

BlobComponentShape sphere(Vec3 c, double radius, double strength) {
  BlobComponentShape s;
  s.center = c;
  s.radius = radius;
  s.strength = strength;
  return s;
}

BlobComponentShape cylinder(Vec3 a, Vec3 b, double radius, double strength) {
  BlobComponentShape s = sphere(a, radius, strength);
  s.cylinder = true;
  s.end = b;
  return s;
}

double surface_radius(double radius, double threshold, double strength) {
  return radius * std::sqrt(1 - std::sqrt(threshold / strength));
}

TEST(Blob, OneSphereComponent) {
  for (double threshold : {0.1, 0.25, 0.6}) {
    Blob b({sphere({1, 2, 3}, 2, 1.5)}, threshold);
    double rs = surface_radius(2, threshold, 1.5);
    Hit h;
    ASSERT_TRUE(b.intersect({{-5, 2, 3}, {1, 0, 0}}, kMinT, BBox::kInf, h));
    EXPECT_NEAR(h.t, 6 - rs, 1e-9);
    EXPECT_NEAR(h.normal.x, -1, 1e-9);
    std::vector<Hit> all;
    b.intersect_all({{1, 2, -10}, {0, 0, 2}}, kMinT, all);  // t halves with |d| = 2
    ASSERT_EQ(all.size(), 2u);
    std::sort(all.begin(), all.end(), [](const Hit& a, const Hit& c) { return a.t < c.t; });
    EXPECT_NEAR(all[0].t, (13 - rs) / 2, 1e-9);
    EXPECT_NEAR(all[1].t, (13 + rs) / 2, 1e-9);
    EXPECT_NEAR(all[1].normal.z, 1, 1e-9);
    EXPECT_TRUE(b.inside({1, 2, 3 + rs * 0.99}));
    EXPECT_FALSE(b.inside({1, 2, 3 + rs * 1.01}));
    EXPECT_NEAR(b.field({1, 2, 3 + rs}), threshold, 1e-12);
  }
}

TEST(Blob, StrengthBelowThresholdHasNoSurface) {
  Blob b({sphere({0, 0, 0}, 1, 0.5)}, 0.6);
  Hit h;
  EXPECT_FALSE(b.intersect({{-5, 0, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_FALSE(b.inside({0, 0, 0}));
}

TEST(Blob, CylinderComponentWithHemisphericalEnds) {
  const double threshold = 0.3, rs = surface_radius(1, threshold, 1);
  Blob b({cylinder({0, 0, 0}, {0, 4, 0}, 1, 1)}, threshold);
  Hit h;
  ASSERT_TRUE(b.intersect({{-5, 2, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));  // the body
  EXPECT_NEAR(h.t, 5 - rs, 1e-9);
  EXPECT_NEAR(h.normal.x, -1, 1e-9);
  ASSERT_TRUE(b.intersect({{0, 10, 0}, {0, -1, 0}}, kMinT, BBox::kInf, h));  // the end cap
  EXPECT_NEAR(h.t, 6 - rs, 1e-9);
  EXPECT_NEAR(h.normal.y, 1, 1e-9);
  // Down the axis: in at the top cap, out at the bottom cap, through three sub-parts.
  std::vector<Hit> all;
  b.intersect_all({{0, 10, 0}, {0, -1, 0}}, kMinT, all);
  ASSERT_EQ(all.size(), 2u);
  std::sort(all.begin(), all.end(), [](const Hit& a, const Hit& c) { return a.t < c.t; });
  EXPECT_NEAR(all[1].t, 10 + rs, 1e-9);
  // A cap point off the axis: 45 degrees around the bottom end.
  Vec3 p{rs / std::sqrt(2.0), -rs / std::sqrt(2.0), 0};
  EXPECT_NEAR(b.field(p), threshold, 1e-12);
  // A ray along the axis but off it, parallel to the body.
  ASSERT_TRUE(b.intersect({{0.5 * rs, 10, 0}, {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 6 - rs * std::sqrt(0.75), 1e-9);
}

TEST(Blob, ComponentTransformMakesAnEllipsoid) {
  BlobComponentShape c = sphere({0, 0, 0}, 1, 1);
  c.transform = math::Transform::scale({3, 1, 1}).then(math::Transform::translate({0, 1, 0}));
  Blob b({c}, 0.25);
  double rs = surface_radius(1, 0.25, 1);
  Hit h;
  ASSERT_TRUE(b.intersect({{-10, 1, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 10 - 3 * rs, 1e-9);
  ASSERT_TRUE(b.intersect({{0, 10, 0}, {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 9 - rs, 1e-9);
  // The normal of an ellipsoid (x/3)^2 + y^2 = rs^2 at 45 degrees of its parameter.
  Vec3 p{3 * rs / std::sqrt(2.0), 1 + rs / std::sqrt(2.0), 0};
  ASSERT_TRUE(b.intersect({p + Vec3(0, 5, 0), {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 5, 1e-9);
  Vec3 want = normalize(Vec3(1.0 / 3, 1, 0));
  EXPECT_NEAR(h.normal.x, want.x, 1e-9);
  EXPECT_NEAR(h.normal.y, want.y, 1e-9);
  BBox box = b.bounds();
  EXPECT_NEAR(box.hi.x, 3, 1e-12);
  EXPECT_NEAR(box.lo.y, 0, 1e-12);
}

TEST(Blob, NegativeStrengthDigsAHole) {
  // A strong positive sphere with a weaker negative one at its centre: along a diameter the
  // field is (1 - d^2/4)^2 - 0.9 (1 - d^2)^2, so the centre is hollow.
  Blob b({sphere({0, 0, 0}, 2, 1), sphere({0, 0, 0}, 1, -0.9)}, 0.3);
  auto field = [](double d) {
    double a = 1 - d * d / 4, c = d < 1 ? 1 - d * d : 0;
    return a * a - 0.9 * c * c;
  };
  EXPECT_FALSE(b.inside({0, 0, 0}));
  EXPECT_NEAR(b.field({0.3, 0, 0}), field(0.3), 1e-12);
  std::vector<Hit> all;
  b.intersect_all({{-5, 0, 0}, {1, 0, 0}}, kMinT, all);
  ASSERT_EQ(all.size(), 4u);
  for (const Hit& h : all) EXPECT_NEAR(field(std::fabs(-5 + h.t)), 0.3, 1e-9);
}

TEST(Blob, RandomRaysMatchTheOracle) {
  BlobComponentShape rotated = cylinder({-1, 0, 0}, {1, 0.5, 0}, 0.8, 1.2);
  rotated.transform =
      math::Transform::rotate({0, 30, 45}).then(math::Transform::scale({1, 1.5, 1}));
  Blob b({sphere({0, 0, 0}, 1.5, 1), sphere({1.2, 0.3, 0}, 1, 0.8), sphere({0, 1, 0.5}, 0.7, -0.6),
          cylinder({0, -1, -1}, {0, -1, 1.5}, 0.6, 1), rotated},
         0.4);
  auto f = [&](const Vec3& p) { return 0.4 - b.field(p); };  // negative inside
  Lcg rng;
  int total = 0;
  for (int i = 0; i < 300; ++i) {
    Vec3 o = rng.vec(-4, 4);
    Vec3 target = rng.vec(-1, 1);
    Ray ray{o, normalize(target - o) * rng.in(0.5, 2)};
    std::vector<double> want = sign_changes(f, ray, kMinT, 20, 2e-3);
    std::vector<Hit> got;
    b.intersect_all(ray, kMinT, got);
    std::sort(got.begin(), got.end(), [](const Hit& a, const Hit& c) { return a.t < c.t; });
    ASSERT_EQ(got.size(), want.size()) << "ray " << i;
    for (size_t k = 0; k < got.size(); ++k) {
      EXPECT_NEAR(got[k].t, want[k], 1e-7);
      Vec3 p = ray.at(got[k].t);
      // The normal against the field's numerical gradient (outward: the field falls).
      const double e = 1e-6;
      Vec3 g{b.field(p + Vec3(e, 0, 0)) - b.field(p - Vec3(e, 0, 0)),
             b.field(p + Vec3(0, e, 0)) - b.field(p - Vec3(0, e, 0)),
             b.field(p + Vec3(0, 0, e)) - b.field(p - Vec3(0, 0, e))};
      Vec3 n = -normalize(g);
      EXPECT_GT(dot(n, got[k].normal), 0.99999) << "ray " << i;
      ++total;
    }
    EXPECT_EQ(got.size() % 2 == 1, b.inside(o)) << "ray " << i;
    Hit h;
    if (!want.empty()) {
      ASSERT_TRUE(b.intersect(ray, kMinT, BBox::kInf, h));
      EXPECT_NEAR(h.t, want.front(), 1e-7);
    } else {
      EXPECT_FALSE(b.intersect(ray, kMinT, BBox::kInf, h));
    }
  }
  EXPECT_GT(total, 200);
}

TEST(Blob, ComponentMaterialsByStrongestField) {
  BlobComponentShape right = sphere({2, 0, 0}, 1.5, 1);
  right.part = 1;
  Blob b({sphere({-2, 0, 0}, 1.5, 1), right}, 0.3, 2);
  Hit h;
  ASSERT_TRUE(b.intersect({{-10, 0, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_EQ(h.shape, &b);
  EXPECT_EQ(h.part, 0u);
  ASSERT_TRUE(b.intersect({{10, 0, 0}, {-1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_EQ(h.part, 1u);
}

}  // namespace
}  // namespace strale::shapes
