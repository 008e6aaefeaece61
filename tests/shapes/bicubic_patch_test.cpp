// bicubic_patch: the Bezier patch of an evenly spaced flat net is the bilinear map (hits at
// known t and uv); a curved patch's hits lie on the true surface at their uv; the subdivision
// makes 2 * 2^u_steps * 2^v_steps triangles, fewer with a flatness; collapsed corners still
// have normals.
#include "shapes/bicubic_patch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "oracle.h"

namespace strale::shapes {
namespace {

PatchNet flat_net() {
  PatchNet net;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) net[size_t(4 * i + j)] = {j / 3.0, 0, i / 3.0};
  return net;
}

PatchNet curved_net() {
  PatchNet net = flat_net();
  const double h[16] = {0, 0.5, -0.5, 0, 0.5, 1, 0.3, 0, 0, -0.8, 0.8, 0.3, 0, 0.5, 0, 0};
  for (int k = 0; k < 16; ++k) net[size_t(k)].y = h[k];
  return net;
}

TEST(BicubicPatch, FlatNetIsTheBilinearMap) {
  PatchNet net = flat_net();
  Vec3 du, dv;
  Vec3 p = patch_point(net, 0.3, 0.8, &du, &dv);
  EXPECT_NEAR(p.x, 0.3, 1e-12);
  EXPECT_NEAR(p.z, 0.8, 1e-12);
  EXPECT_NEAR(du.x, 1, 1e-12);
  EXPECT_NEAR(dv.z, 1, 1e-12);
  Mesh mesh(bicubic_patch_mesh(net, 2, 3, 0, math::Transform{}));
  EXPECT_EQ(mesh.triangle_count(), 2u * 4 * 8);
  Hit h;
  Mesh::Detail d;
  ASSERT_TRUE(mesh.intersect_detail({{0.3, 5, 0.7}, {0, -1, 0}}, kMinT, BBox::kInf, h, d));
  EXPECT_NEAR(h.t, 5, 1e-12);
  EXPECT_NEAR(d.uv.x, 0.3, 1e-12);
  EXPECT_NEAR(d.uv.y, 0.7, 1e-12);
  EXPECT_NEAR(std::fabs(h.normal.y), 1, 1e-12);
  // Flat already: a flatness stops the subdivision at once.
  EXPECT_EQ(Mesh(bicubic_patch_mesh(net, 4, 4, 0.01, math::Transform{})).triangle_count(), 2u);
}

TEST(BicubicPatch, HitsLieOnTheSurface) {
  PatchNet net = curved_net();
  Mesh fine(bicubic_patch_mesh(net, 6, 6, 0, math::Transform{}));
  Mesh coarse(bicubic_patch_mesh(net, 6, 6, 0.05, math::Transform{}));
  EXPECT_LT(coarse.triangle_count(), fine.triangle_count());
  test::Lcg rng;
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 target{rng.in(0.05, 0.95), 0, rng.in(0.05, 0.95)};
    Vec3 o = target + Vec3(rng.in(-1, 1), 4, rng.in(-1, 1));
    Ray ray{o, target - o};
    Hit h;
    Mesh::Detail d;
    if (!fine.intersect_detail(ray, kMinT, BBox::kInf, h, d)) continue;
    ++hits;
    // The triangle is within the chord error of the patch point at the same uv.
    Vec3 p = ray.at(h.t), q = patch_point(net, d.uv.x, d.uv.y);
    EXPECT_LT(length(p - q), 2e-3);
    EXPECT_GT(std::fabs(dot(h.normal, patch_normal(net, d.uv.x, d.uv.y))), 0.99);
  }
  EXPECT_GT(hits, 150);
}

TEST(BicubicPatch, CollapsedEdgeHasNormals) {
  PatchNet net = curved_net();
  for (int j = 0; j < 4; ++j) net[size_t(j)] = {0.5, 0, 0};  // the v = 0 row is one point
  Vec3 n = patch_normal(net, 0.2, 0);
  EXPECT_NEAR(length(n), 1, 1e-12);
  // Transformed into world space.
  auto in = bicubic_patch_mesh(net, 1, 1, 0, math::Transform::translate({0, 10, 0}));
  for (const Vec3& p : in.positions) EXPECT_GE(p.y, 9);
}

}  // namespace
}  // namespace strale::shapes
