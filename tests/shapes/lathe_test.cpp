// lathe: a cylinder wall, a cone and a washer from linear profiles at known t; curved profiles
// of every spline kind against sampling of the inside test (itself checked against a dense
// polyline's even-odd rule).
#include "shapes/lathe.h"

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

TEST(Lathe, LinearProfiles) {
  Lathe wall(open_profile(ProfileKind::Linear, {{1, 0}, {1, 2}}));
  auto all = sorted_hits(wall, {{-5, 1, 0}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 4, 1e-12);
  EXPECT_NEAR(all[1].t, 6, 1e-12);
  EXPECT_NEAR(std::fabs(all[0].normal.x), 1, 1e-12);
  // A cone r = y, hit by a slanted ray along its surface line's normal plane.
  Lathe cone(open_profile(ProfileKind::Linear, {{0, 0}, {1, 1}}));
  Hit h;
  ASSERT_TRUE(cone.intersect({{-5, 0.5, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 4.5, 1e-12);
  ASSERT_TRUE(cone.intersect({{0.5, 5, 0}, {0, -2, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 2.25, 1e-12);
  // A washer: a closed square profile.
  Lathe washer(open_profile(ProfileKind::Linear, {{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0.5, 0}}));
  all = sorted_hits(washer, {{0, 5, 0.75}, {0, -1, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 4, 1e-12);
  EXPECT_NEAR(all[0].normal.y, 1, 1e-12);
  EXPECT_NEAR(all[1].t, 5, 1e-12);
  EXPECT_NEAR(all[1].normal.y, -1, 1e-12);
  EXPECT_TRUE(washer.inside({0, 0.5, -0.75}));
  EXPECT_FALSE(washer.inside({0, 0.5, 0.25}));
  all = sorted_hits(washer, {{-5, 0.5, 0}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 4u);
  const double want[] = {4, 4.5, 5.5, 6}, nx[] = {-1, 1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(all[i].t, want[i], 1e-12);
    EXPECT_NEAR(all[i].normal.x, nx[i], 1e-12);
  }
}

std::vector<Vec2> closed_profile() {
  return {{0.5, 0}, {1.2, 0.2}, {0.8, 1}, {1.4, 1.8}, {0.3, 2}, {0.6, 1}, {0.5, 0}};
}

TEST(Lathe, InsideCurvesMatchesAPolyline) {
  for (ProfileKind kind : {ProfileKind::Linear, ProfileKind::Cubic}) {
    std::vector<Vec2> p = closed_profile();
    if (kind == ProfileKind::Cubic) {  // closed: a control point before and after
      p.insert(p.begin(), p[p.size() - 2]);
      p.push_back(p[2]);
    }
    auto segs = open_profile(kind, p);
    for (double x = 0; x < 1.6; x += 0.037)
      for (double y = -0.1; y < 2.2; y += 0.041) {
        int c = 0;
        for (const Segment2& s : segs)
          for (int i = 0; i < 2000; ++i) {
            Vec2 a = s.at(i / 2000.0), b = s.at((i + 1) / 2000.0);
            if ((a.y > y) != (b.y > y) && a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x) > x) ++c;
          }
        EXPECT_EQ(c % 2 == 1, inside_curves(segs, x, y)) << x << " " << y;
      }
  }
}

TEST(Lathe, RandomRaysAgainstSampling) {
  std::vector<Vec2> base = closed_profile();
  std::vector<std::pair<ProfileKind, std::vector<Vec2>>> cases;
  cases.push_back({ProfileKind::Linear, base});
  std::vector<Vec2> q = base;
  q.insert(q.begin(), base[base.size() - 2]);
  cases.push_back({ProfileKind::Quadratic, q});
  std::vector<Vec2> c = q;
  c.push_back(base[1]);
  cases.push_back({ProfileKind::Cubic, c});
  cases.push_back(
      {ProfileKind::Bezier,
       {{0.5, 0}, {1.5, 0}, {1.5, 2}, {0.5, 2}, {0.5, 2}, {0.9, 1.3}, {0.2, 0.7}, {0.5, 0}}});
  test::Lcg rng;
  for (const auto& [kind, pts] : cases) {
    Lathe l(open_profile(kind, pts));
    auto f = [&](const Vec3& p) { return l.inside(p) ? -1.0 : 1.0; };
    int total = 0;
    for (int i = 0; i < 150; ++i) {
      Vec3 o = rng.vec(-3, 3), target = rng.vec(-1, 1);
      target.y += 1;
      Ray ray{o, normalize(target - o)};
      std::vector<double> want = test::sign_changes(f, ray, kMinT, 8, 4e-3);
      auto got = sorted_hits(l, ray);
      ASSERT_EQ(got.size(), want.size()) << int(kind) << " ray " << i;
      for (size_t k = 0; k < got.size(); ++k) {
        EXPECT_NEAR(got[k].t, want[k], 1e-7);
        Vec3 p = ray.at(got[k].t);
        EXPECT_TRUE(l.inside(p - got[k].normal * 1e-5) && !l.inside(p + got[k].normal * 1e-5))
            << int(kind) << " ray " << i;
      }
      total += int(got.size());
    }
    EXPECT_GT(total, 100);
  }
}

TEST(Lathe, UvAroundAndAlongTheProfile) {
  // As measured on POV-Ray 3.7: u around y from +x towards +z, v = (segment + s) / segments.
  Lathe l(open_profile(ProfileKind::Linear, {{1, 0}, {1, 1}, {1, 1.5}, {1, 3}}));
  Hit h;
  ASSERT_TRUE(l.intersect({{0, 0.5, -5}, {0, 0, 1}}, kMinT, BBox::kInf, h));  // -z, segment 0
  Vec2 uv = l.surface_uv({}, {}, h);
  EXPECT_NEAR(uv.x, 0.75, 1e-12);
  EXPECT_NEAR(uv.y, 0.5 / 3, 1e-12);
  ASSERT_TRUE(l.intersect({{-5, 2.7, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));  // -x, segment 2
  uv = l.surface_uv({}, {}, h);
  EXPECT_NEAR(uv.x, 0.5, 1e-12);
  EXPECT_NEAR(uv.y, (2 + 0.8) / 3, 1e-12);
}

}  // namespace
}  // namespace strale::shapes
