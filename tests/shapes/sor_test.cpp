// sor: constant radius (a capped cylinder), r^2 linear in y (which the Hermite cubic
// reproduces exactly: hits and normals in closed form), open ends, and random rays against
// sampling of the inside test.
#include "shapes/sor.h"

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

TEST(Sor, ConstantRadiusIsACappedCylinder) {
  Sor s({{1, 0}, {1, 1}, {1, 2}, {1, 3}}, false);
  auto all = sorted_hits(s, {{-5, 1.5, 0}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 4, 1e-9);
  EXPECT_NEAR(all[0].normal.x, -1, 1e-9);
  EXPECT_NEAR(all[1].t, 6, 1e-9);
  all = sorted_hits(s, {{0.3, 5, 0}, {0, -1, 0}});  // the caps at the inner points' heights
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 3, 1e-12);
  EXPECT_NEAR(all[0].normal.y, 1, 1e-12);
  EXPECT_NEAR(all[1].t, 4, 1e-12);
  EXPECT_NEAR(all[1].normal.y, -1, 1e-12);
  EXPECT_TRUE(s.inside({0, 1.5, 0.9}));
  EXPECT_FALSE(s.inside({0, 2.5, 0}));
  BBox b = s.bounds();
  EXPECT_NEAR(b.hi.x, 1, 1e-12);
  EXPECT_NEAR(b.lo.y, 1, 1e-12);
  EXPECT_NEAR(b.hi.y, 2, 1e-12);
  Sor open({{1, 0}, {1, 1}, {1, 2}, {1, 3}}, true);
  EXPECT_TRUE(sorted_hits(open, {{0.3, 5, 0}, {0, -1, 0}}).empty());
}

TEST(Sor, LinearSquaredRadius) {
  Sor s({{0, 0}, {1, 1}, {std::sqrt(2.0), 2}, {std::sqrt(3.0), 3}}, false);
  EXPECT_NEAR(s.radius2(1.44), 1.44, 1e-12);
  Hit h;
  ASSERT_TRUE(s.intersect({{-5, 1.44, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 5 - 1.2, 1e-9);
  Vec3 want = normalize(Vec3(-2.4, -1, 0));  // the gradient of x^2 + z^2 - y
  EXPECT_NEAR(dot(h.normal, want), 1, 1e-9);
}

TEST(Sor, RandomRaysAgainstSampling) {
  Sor s({{0.2, -0.5}, {0.6, 0}, {1.1, 0.4}, {0.5, 1}, {0.9, 1.6}, {0.3, 2}, {0.7, 2.5}}, false);
  auto f = [&](const Vec3& p) { return s.inside(p) ? -1.0 : 1.0; };
  test::Lcg rng;
  int total = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 o = rng.vec(-3, 3), target = rng.vec(-0.8, 0.8);
    target.y += 1;
    Ray ray{o, normalize(target - o) * 1.5};
    std::vector<double> want = test::sign_changes(f, ray, kMinT, 6, 1e-3);
    auto got = sorted_hits(s, ray);
    ASSERT_EQ(got.size(), want.size()) << "ray " << i;
    for (size_t k = 0; k < got.size(); ++k) {
      EXPECT_NEAR(got[k].t, want[k], 1e-7);
      Vec3 p = ray.at(got[k].t);
      EXPECT_TRUE(s.inside(p - got[k].normal * 1e-5) && !s.inside(p + got[k].normal * 1e-5));
    }
    total += int(got.size());
  }
  EXPECT_GT(total, 150);
}

TEST(Sor, UvAroundAndAlongTheHeights) {
  // As measured on POV-Ray 3.7: v = (segment + s) / segments, s linear in the height.
  Sor s({{1, -1}, {1, 0}, {1, 0.5}, {1, 2}, {1, 3}}, false);
  Hit h;
  ASSERT_TRUE(s.intersect({{0, 0.3, -5}, {0, 0, 1}}, kMinT, BBox::kInf, h));
  Vec2 uv = s.surface_uv({}, {}, h);
  EXPECT_NEAR(uv.x, 0.75, 1e-12);
  EXPECT_NEAR(uv.y, 0.3, 1e-9);
  ASSERT_TRUE(s.intersect({{5, 1.7, 0}, {-1, 0, 0}}, kMinT, BBox::kInf, h));
  uv = s.surface_uv({}, {}, h);
  EXPECT_NEAR(uv.x, 0, 1e-12);
  EXPECT_NEAR(uv.y, (1 + 1.2 / 1.5) / 2, 1e-9);
}

}  // namespace
}  // namespace strale::shapes
