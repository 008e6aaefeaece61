// The BVH against brute force on random scenes.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "accel/bvh.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace strale;
using math::Ray;
using math::Vec3;

namespace {

struct RandomScene {
  std::vector<std::unique_ptr<shapes::Shape>> owned;
  std::vector<const shapes::Shape*> ptrs;
};

RandomScene make_scene(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-10, 10), rad(0.05, 1.5), off(-1, 1);
  RandomScene s;
  for (int i = 0; i < n; ++i) {
    Vec3 c{pos(rng), pos(rng), pos(rng)};
    if (i % 2)
      s.owned.push_back(std::make_unique<shapes::Sphere>(c, rad(rng)));
    else
      s.owned.push_back(std::make_unique<shapes::Triangle>(
          c, c + Vec3{off(rng), off(rng), off(rng)}, c + Vec3{off(rng), off(rng), off(rng)}));
    s.ptrs.push_back(s.owned.back().get());
  }
  return s;
}

bool brute(const RandomScene& s, const Ray& r, double tmax, shapes::Hit& best) {
  bool found = false;
  for (const auto* sh : s.ptrs) {
    shapes::Hit h;
    if (sh->intersect(r, shapes::kMinT, tmax, h)) {
      best = h;
      tmax = h.t;
      found = true;
    }
  }
  return found;
}

// The BVH over the shapes' boxes, asked as the scene asks it.
struct ShapeBvh {
  std::vector<const shapes::Shape*> shapes;
  accel::Bvh bvh;
  explicit ShapeBvh(const std::vector<const shapes::Shape*>& in) {
    std::vector<math::BBox> boxes;
    for (const auto* s : in) boxes.push_back(s->bounds());
    bvh = accel::Bvh(boxes);
    for (uint32_t k : bvh.order()) shapes.push_back(in[k]);
  }
  bool intersect(const Ray& r, double tmin, double tmax, shapes::Hit& h) const {
    return bvh.nearest(accel::RayInfo(r), tmin, tmax, [&](uint32_t slot, double& hi) {
      if (!shapes[slot]->intersect(r, tmin, hi, h)) return false;
      hi = h.t;
      return true;
    });
  }
  bool occluded(const Ray& r, double tmin, double tmax) const {
    shapes::Hit h;
    return bvh.any(accel::RayInfo(r), tmin, tmax,
                   [&](uint32_t slot) { return shapes[slot]->intersect(r, tmin, tmax, h); });
  }
  int depth() const { return bvh.depth(); }
  math::BBox bounds() const { return bvh.bounds(); }
};

}  // namespace

class BvhRandom : public ::testing::TestWithParam<int> {};

TEST_P(BvhRandom, NearestHitEqualsBruteForce) {
  const int n = GetParam();
  RandomScene s = make_scene(1234 + n, n);
  ShapeBvh bvh(s.ptrs);
  std::mt19937 rng(99 + n);
  std::uniform_real_distribution<double> pos(-15, 15), dir(-1, 1);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    Ray r{{pos(rng), pos(rng), pos(rng)}, normalize(Vec3{dir(rng), dir(rng), dir(rng)})};
    if (i % 50 == 0) r.direction = {0, 0, 1};  // axis-parallel rays: infinite 1/d
    shapes::Hit a, b;
    bool fa = brute(s, r, math::BBox::kInf, a);
    bool fb = bvh.intersect(r, shapes::kMinT, math::BBox::kInf, b);
    ASSERT_EQ(fa, fb) << "ray " << i;
    if (fa) {
      ++hits;
      EXPECT_EQ(a.t, b.t);
      EXPECT_EQ(a.shape, b.shape);
      // Any-hit agrees too, on the segment up to just past the nearest hit.
      EXPECT_TRUE(bvh.occluded(r, shapes::kMinT, a.t * 1.0001 + 1e-9));
      EXPECT_FALSE(bvh.occluded(r, shapes::kMinT, a.t * 0.9999));
    }
  }
  if (n >= 64) {
    EXPECT_GT(hits, 10);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, BvhRandom, ::testing::Values(1, 2, 7, 64, 500));

TEST(Bvh, TreeIsShallowAndBoundsEverything) {
  RandomScene s = make_scene(7, 1000);
  ShapeBvh bvh(s.ptrs);
  EXPECT_LT(bvh.depth(), 40);
  math::BBox all;
  for (const auto* p : s.ptrs) all.extend(p->bounds());
  EXPECT_EQ(bvh.bounds().lo, all.lo);
  EXPECT_EQ(bvh.bounds().hi, all.hi);
}

TEST(Bvh, EmptyNeverHits) {
  ShapeBvh bvh(std::vector<const shapes::Shape*>{});
  shapes::Hit h;
  EXPECT_FALSE(bvh.intersect({{0, 0, 0}, {0, 0, 1}}, 0, 1e30, h));
}

TEST(Bvh, ManyCoincidentShapesStayTraversable) {
  std::vector<std::unique_ptr<shapes::Shape>> owned;
  std::vector<const shapes::Shape*> ptrs;
  for (int i = 0; i < 5000; ++i) {
    owned.push_back(std::make_unique<shapes::Sphere>(Vec3{0, 0, 0}, 1 + (i % 3) * 1e-9));
    ptrs.push_back(owned.back().get());
  }
  ShapeBvh bvh(ptrs);
  EXPECT_LT(bvh.depth(), 128);
  shapes::Hit h;
  ASSERT_TRUE(bvh.intersect({{0, 0, -5}, {0, 0, 1}}, shapes::kMinT, 1e30, h));
  EXPECT_NEAR(h.t, 4, 1e-8);
}

TEST(Sphere, DegenerateRadiusIsNeverHit) {
  shapes::Sphere s({0, 0, 0}, 0);
  shapes::Hit h;
  EXPECT_FALSE(s.intersect({{0, 0, -5}, {0, 0, 1}}, shapes::kMinT, 1e30, h));
}
