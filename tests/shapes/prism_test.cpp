// prism: a unit square swept from 0 to 2 (side and cap hits at known t), a square with a
// square hole (two sub-outlines), open prisms, the conic pyramid, and curved outlines of every
// spline kind against an oracle that replaces each segment by a dense polyline.
#include "shapes/prism.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oracle.h"

namespace strale::shapes {
namespace {

std::vector<Vec2> square(double lo, double hi) {
  return {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}, {lo, lo}};
}

std::vector<Hit> sorted_hits(const Shape& s, const Ray& r) {
  std::vector<Hit> all;
  s.intersect_all(r, kMinT, all);
  std::sort(all.begin(), all.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  return all;
}

TEST(Prism, LinearSquare) {
  Prism p(closed_outlines(ProfileKind::Linear, square(0, 1)), 0, 2, false, false);
  auto all = sorted_hits(p, {{-1, 1, 0.5}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].t, 1, 1e-12);
  EXPECT_NEAR(all[0].normal.x, -1, 1e-12);
  EXPECT_NEAR(all[1].t, 2, 1e-12);
  EXPECT_NEAR(all[1].normal.x, 1, 1e-12);
  Hit h;
  ASSERT_TRUE(p.intersect({{0.5, 5, 0.25}, {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 3, 1e-12);
  EXPECT_NEAR(h.normal.y, 1, 1e-12);
  EXPECT_TRUE(p.inside({0.5, 1, 0.5}));
  EXPECT_FALSE(p.inside({0.5, 2.5, 0.5}));
  EXPECT_FALSE(p.inside({1.5, 1, 0.5}));
  BBox b = p.bounds();
  EXPECT_EQ(b.lo, Vec3(0, 0, 0));
  EXPECT_EQ(b.hi, Vec3(1, 2, 1));
  // Open: no caps, so straight down through the middle meets nothing.
  Prism open(closed_outlines(ProfileKind::Linear, square(0, 1)), 0, 2, false, true);
  EXPECT_FALSE(open.intersect({{0.5, 5, 0.25}, {0, -1, 0}}, kMinT, BBox::kInf, h));
  EXPECT_EQ(sorted_hits(open, {{-1, 1, 0.5}, {1, 0, 0}}).size(), 2u);
}

TEST(Prism, SubOutlineMakesAHole) {
  std::vector<Vec2> pts = square(0, 3), hole = square(1, 2);
  pts.insert(pts.end(), hole.begin(), hole.end());
  auto outline = closed_outlines(ProfileKind::Linear, pts);
  EXPECT_EQ(outline.size(), 8u);  // no join between the two
  Prism p(outline, 0, 1, false, false);
  EXPECT_FALSE(p.inside({1.5, 0.5, 1.5}));
  EXPECT_TRUE(p.inside({0.5, 0.5, 1.5}));
  auto all = sorted_hits(p, {{-1, 0.5, 1.5}, {1, 0, 0}});
  ASSERT_EQ(all.size(), 4u);
  const double want[] = {1, 2, 3, 4};
  const double nx[] = {-1, 1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(all[i].t, want[i], 1e-12);
    EXPECT_NEAR(all[i].normal.x, nx[i], 1e-12);  // the hole's walls face into the hole
  }
  Hit h;  // down through the hole: nothing
  EXPECT_FALSE(p.intersect({{1.5, 5, 1.5}, {0, -1, 0}}, kMinT, BBox::kInf, h));
}

TEST(Prism, ConicSweepIsAPyramid) {
  Prism p(closed_outlines(ProfileKind::Linear, square(-1, 1)), 0, 1, true, false);
  Hit h;
  ASSERT_TRUE(p.intersect({{-5, 0.5, 0}, {1, 0, 0}}, kMinT, BBox::kInf, h));
  EXPECT_NEAR(h.t, 4.5, 1e-12);
  Vec3 want = normalize(Vec3(-1, -1, 0));
  EXPECT_NEAR(dot(h.normal, want), 1, 1e-12);
  ASSERT_TRUE(p.intersect({{0.2, 5, 0.3}, {0, -1, 0}}, kMinT, BBox::kInf, h));  // the top cap
  EXPECT_NEAR(h.t, 4, 1e-12);
  EXPECT_TRUE(p.inside({0.2, 0.5, 0.2}));
  EXPECT_FALSE(p.inside({0.6, 0.5, 0.2}));
  BBox b = p.bounds();
  EXPECT_NEAR(b.lo.x, -1, 1e-12);
  EXPECT_NEAR(b.lo.y, 0, 1e-12);
}

// The polyline oracle: the outline sampled densely, the side hits as segment crossings.
std::vector<double> polyline_hits(const std::vector<Segment2>& segs, const Ray& r, double y0,
                                  double y1) {
  std::vector<double> out;
  for (const Segment2& s : segs) {
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      Vec2 a = s.at(double(i) / n), b = s.at(double(i + 1) / n);
      // Solve o + t d = a + u (b - a) in x-z.
      double ex = b.x - a.x, ez = b.y - a.y;
      double den = r.direction.x * ez - r.direction.z * ex;
      if (den == 0) continue;
      double t = ((a.x - r.origin.x) * ez - (a.y - r.origin.z) * ex) / den;
      double u = ((a.x - r.origin.x) * r.direction.z - (a.y - r.origin.z) * r.direction.x) / den;
      double y = r.origin.y + t * r.direction.y;
      if (u >= 0 && u < 1 && t > kMinT && y >= y0 && y <= y1) out.push_back(t);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Prism, CurvedOutlinesAgainstPolylines) {
  // A blobby closed outline for each kind, as the SDL would have closed it.
  std::vector<Vec2> ring = {{1, 0},      {0.6, 0.9},   {-0.4, 1.1},
                            {-1.2, 0.2}, {-0.5, -0.9}, {0.7, -0.8}};
  struct Case {
    ProfileKind kind;
    std::vector<Vec2> pts;
  };
  std::vector<Case> cases;
  {  // quadratic: a leading control point, then the ring back to its first point
    std::vector<Vec2> q = {ring.back()};
    q.insert(q.end(), ring.begin(), ring.end());
    q.push_back(ring[0]);
    cases.push_back({ProfileKind::Quadratic, q});
    std::vector<Vec2> c = q;  // cubic: also one control point after
    c.push_back(ring[1]);
    cases.push_back({ProfileKind::Cubic, c});
  }
  {  // Bezier: three segments with their inner control points
    std::vector<Vec2> b = {{1, 0},      {1, 0.8},    {0.2, 1.2},   {-0.5, 0.9},
                           {-0.5, 0.9}, {-1.3, 0.5}, {-1.2, -0.8}, {-0.3, -1},
                           {-0.3, -1},  {0.5, -1.1}, {1, -0.6},    {1, 0}};
    cases.push_back({ProfileKind::Bezier, b});
  }
  test::Lcg rng;
  for (const Case& c : cases) {
    auto segs = closed_outlines(c.kind, c.pts);
    ASSERT_FALSE(segs.empty());
    Prism p(segs, -1, 1, false, true);
    int total = 0;
    for (int i = 0; i < 150; ++i) {
      Vec3 o = rng.vec(-3, 3), target = rng.vec(-0.7, 0.7);
      o.y = rng.in(-0.5, 0.5);
      // Every other ray level, so that it cannot leave through the open ends and the parity
      // of its hits must tell whether it starts inside.
      bool level = i % 2 == 0;
      if (level) target.y = o.y;
      Ray ray{o, normalize(target - o)};
      std::vector<double> want = polyline_hits(segs, ray, -1, 1);
      auto got = sorted_hits(p, ray);
      ASSERT_EQ(got.size(), want.size()) << int(c.kind) << " ray " << i;
      for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k].t, want[k], 1e-5);
      if (level) {
        EXPECT_EQ(got.size() % 2 == 1, p.inside(o)) << int(c.kind) << " ray " << i;
      }
      total += int(got.size());
    }
    EXPECT_GT(total, 100);
  }
}

TEST(Profile, SplinesInterpolateTheirPoints) {
  std::vector<Vec2> p = {{0, 0}, {1, 2}, {3, 1}, {4, 4}, {6, 3}};
  auto lin = open_profile(ProfileKind::Linear, p);
  ASSERT_EQ(lin.size(), 4u);
  auto quad = open_profile(ProfileKind::Quadratic, p);
  ASSERT_EQ(quad.size(), 3u);
  auto cub = open_profile(ProfileKind::Cubic, p);
  ASSERT_EQ(cub.size(), 2u);
  for (size_t i = 0; i < quad.size(); ++i) {
    EXPECT_EQ(quad[i].at(0), p[i + 1]);
    EXPECT_NEAR(quad[i].at(1).x, p[i + 2].x, 1e-12);
    // The slope at a segment's start is the central difference of its neighbours.
    Vec2 t = quad[i].tangent(0), want = (p[i + 2] - p[i]) * 0.5;
    EXPECT_NEAR(t.x, want.x, 1e-12);
    EXPECT_NEAR(t.y, want.y, 1e-12);
  }
  for (size_t i = 0; i < cub.size(); ++i) {
    EXPECT_EQ(cub[i].at(0), p[i + 1]);
    EXPECT_NEAR(cub[i].at(1).y, p[i + 2].y, 1e-12);
    Vec2 t = cub[i].tangent(0), want = (p[i + 2] - p[i]) * 0.5;  // Catmull-Rom
    EXPECT_NEAR(t.x, want.x, 1e-12);
    EXPECT_NEAR(t.y, want.y, 1e-12);
  }
  EXPECT_NEAR(cub[0].tangent(1).x, cub[1].tangent(0).x, 1e-12);  // C1 at the joins
}

}  // namespace
}  // namespace strale::shapes
