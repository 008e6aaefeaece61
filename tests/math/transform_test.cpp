#include <gtest/gtest.h>

#include "math/bbox.h"
#include "math/matrix.h"

using namespace strale::math;

static void expect_near(const Vec3& a, const Vec3& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Transform, RotateFollowsPovRaysLeftHandedRule) {
  // POV-Ray: rotate 90 about z takes +x to +y; about y takes +x to -z; about x takes +y to +z.
  expect_near(Transform::rotate({0, 0, 90}).point({1, 0, 0}), {0, 1, 0});
  expect_near(Transform::rotate({0, 90, 0}).point({1, 0, 0}), {0, 0, -1});
  expect_near(Transform::rotate({90, 0, 0}).point({0, 1, 0}), {0, 0, 1});
}

TEST(Transform, RotateAxisAgreesWithRotate) {
  for (double a : {10.0, 45.0, 90.0, 200.0}) {
    Vec3 p{0.3, -1.2, 2.5};
    expect_near(Transform::rotate({a, 0, 0}).point(p), Transform::rotate_axis({1, 0, 0}, a).point(p));
    expect_near(Transform::rotate({0, a, 0}).point(p), Transform::rotate_axis({0, 1, 0}, a).point(p));
    expect_near(Transform::rotate({0, 0, a}).point(p), Transform::rotate_axis({0, 0, 1}, a).point(p));
  }
}

TEST(Transform, ComposesInOrderAndInverts) {
  Transform t = Transform::scale({2, 3, 4}).then(Transform::rotate({30, 40, 50}))
                    .then(Transform::translate({1, 2, 3}));
  Vec3 p{0.5, -0.25, 2};
  Vec3 expected =
      Transform::rotate({30, 40, 50}).point(Vec3{1, -0.75, 8}) + Vec3{1, 2, 3};
  expect_near(t.point(p), expected);
  expect_near(t.inverse_point(t.point(p)), p);
  Matrix4 inv;
  ASSERT_TRUE(t.matrix().invert(inv));
  expect_near(Transform(t.matrix(), inv).inverse_point(t.point(p)), p);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
  Transform t = Transform::scale({1, 5, 1}).then(Transform::rotate({0, 0, 30}));
  Vec3 n = normalize(Vec3{1, 1, 0});  // normal of the plane x + y = 0
  Vec3 tangent{1, -1, 0};
  EXPECT_NEAR(dot(t.normal(n), t.vector(tangent)), 0, 1e-12);
}

TEST(BBox, SlabTest) {
  BBox b({-1, -1, -1}, {1, 1, 1});
  Vec3 o{-5, 0, 0}, d{1, 0, 0};
  Vec3 inv{1 / d.x, 1 / d.y, 1 / d.z};
  double t0 = 0, t1 = 1e30;
  ASSERT_TRUE(b.intersect(o, inv, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 4);
  EXPECT_DOUBLE_EQ(t1, 6);
  Vec3 o2{-5, 2, 0};
  t0 = 0; t1 = 1e30;
  EXPECT_FALSE(b.intersect(o2, inv, t0, t1));
}
