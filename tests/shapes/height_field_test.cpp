// height_field: the grid walk against every cell's two triangles tested one by one, for the
// nearest hit and for every hit, over a rough random grid with a water level, under a
// transform that rotates, scales unevenly and mirrors.
#include "shapes/height_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oracle.h"
#include "shapes/triangle.h"

namespace strale::shapes {
namespace {

struct Case {
  HeightGrid grid;
  math::Transform to_world;
  double water = 0.3;
};

Case make_case(int nx, int nz) {
  test::Lcg rng;
  Case c;
  c.grid.nx = nx, c.grid.nz = nz;
  for (int i = 0; i < nx * nz; ++i) c.grid.height.push_back(rng.next());
  c.to_world = math::Transform::scale({3, 0.5, -2})
                   .then(math::Transform::rotate({20, 35, 10}))
                   .then(math::Transform::translate({0.5, -1, 2}));
  return c;
}

// Every drawn triangle's crossing, in world space, sorted.
std::vector<double> brute_force(const Case& c, const Ray& ray) {
  const HeightGrid& g = c.grid;
  auto at = [&](int ix, int iz) {
    return c.to_world.point({ix / double(g.nx - 1), g.at(ix, iz), iz / double(g.nz - 1)});
  };
  std::vector<double> out;
  auto test = [&](int ax, int az, int bx, int bz, int cx, int cz) {
    if (g.at(ax, az) < c.water && g.at(bx, bz) < c.water && g.at(cx, cz) < c.water) return;
    Vec3 a = at(ax, az), b = at(bx, bz), d = at(cx, cz);
    double t, u, v;
    if (Triangle::hit_uv(a, b - a, d - a, ray, kMinT, BBox::kInf, t, u, v)) out.push_back(t);
  };
  for (int iz = 0; iz + 1 < g.nz; ++iz)
    for (int ix = 0; ix + 1 < g.nx; ++ix) {
      test(ix, iz, ix + 1, iz + 1, ix + 1, iz);
      test(ix, iz, ix, iz + 1, ix + 1, iz + 1);
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(HeightField, GridWalkFindsWhatEveryTriangleFinds) {
  for (auto [nx, nz] : {std::pair{2, 2}, {9, 5}, {33, 17}}) {
    Case c = make_case(nx, nz);
    HeightField hf(c.grid, c.to_world, false, c.water);
    BBox box = hf.bounds();
    test::Lcg rng;
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
      Vec3 o = box.center() + rng.vec(-6, 6);
      Vec3 target = box.lo + (box.hi - box.lo) * Vec3(rng.next(), rng.next(), rng.next());
      Ray ray{o, normalize(target - o)};
      std::vector<double> want = brute_force(c, ray);
      std::vector<Hit> all;
      hf.intersect_all(ray, kMinT, all);
      std::vector<double> got;
      for (const Hit& h : all) got.push_back(h.t);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got.size(), want.size()) << nx << "x" << nz << " ray " << i;
      for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9);
      Hit h;
      ASSERT_EQ(hf.intersect(ray, kMinT, BBox::kInf, h), !want.empty());
      if (want.empty()) continue;
      ++hits;
      EXPECT_NEAR(h.t, want[0], 1e-9);
      EXPECT_EQ(h.shape, &hf);
      EXPECT_NEAR(length(h.normal), 1, 1e-12);
    }
    EXPECT_GT(hits, 100);
  }
}

TEST(HeightField, BoundsHoldEveryDrawnTriangle) {
  Case c = make_case(17, 9);
  HeightField hf(c.grid, c.to_world, true, c.water);
  const HeightGrid& g = c.grid;
  BBox box = hf.bounds();
  for (int iz = 0; iz < g.nz; ++iz)
    for (int ix = 0; ix < g.nx; ++ix) {
      Vec3 p = c.to_world.point({ix / double(g.nx - 1), g.at(ix, iz), iz / double(g.nz - 1)});
      if (g.at(ix, iz) >= c.water) EXPECT_TRUE(box.contains(p)) << ix << " " << iz;
    }
}

// POV-Ray 3.7's smooth normals, measured with trace() on `height_field { function N, N { f }
// smooth }` (the probe scenes in tests/render/probes/height_field_normals.pov and
// docs/shapes.md): the grid is f at x = ix / (N - 1), the same along z.
struct NormalCase {
  const char* name;
  int n;
  double (*f)(double);
  double x, z;    // where the vertical ray meets the unit square
  double nx, ny;  // POV-Ray's normal there (nz = 0)
};

TEST(HeightField, SmoothNormalsAsPovRayMakesThem) {
  const NormalCase cases[] = {
      {"x", 9, [](double x) { return x; }, 0.4321, 0.4123, -0.799982, 0.600023},
      {"0.3 x", 9, [](double x) { return 0.3 * x; }, 0.4321, 0.4123, -0.294069, 0.955784},
      {"0.1 x", 9, [](double x) { return 0.1 * x; }, 0.4321, 0.4123, -0.099498, 0.995038},
      {"0.1 x", 65, [](double x) { return 0.1 * x; }, 0.4321, 0.4123, -0.099803, 0.995007},
      {"x", 257, [](double x) { return x; }, 0.4321, 0.4123, -0.709853, 0.704350},
      {"x x", 9, [](double x) { return x * x; }, 0.5626, 0.4, -0.755509, 0.655138},
      {"step", 9, [](double x) { return x > 0.5 ? 1.0 : 0.0; }, 0.4999, 0.4, -0.000122, 1},
      {"step", 9, [](double x) { return x > 0.5 ? 1.0 : 0.0; }, 0.5626, 0.4, -0.000122, 1},
      {"kink", 9, [](double x) { return x > 0.4 ? x - 0.4 : 0.0; }, 0.4999, 0.4, -0.706685,
       0.707528},
      {"4 x", 65, [](double x) { return std::min(4 * x, 1.0); }, 0.125, 0.41, -0.976897, 0.213709},
      {"32 x", 65, [](double x) { return std::min(32 * x, 1.0); }, 0.015625, 0.41, -1, 0},
      {"64 x", 65, [](double x) { return std::min(64 * x, 1.0); }, 0.0078125, 0.41, -0.707452,
       0.706761},
  };
  for (const NormalCase& c : cases) {
    HeightGrid g;
    g.nx = g.nz = c.n;
    for (int iz = 0; iz < c.n; ++iz)
      for (int ix = 0; ix < c.n; ++ix) g.height.push_back(float(c.f(ix / double(c.n - 1))));
    HeightField hf(g, math::Transform{}, true, 0);
    Hit h;
    ASSERT_TRUE(hf.intersect(Ray{{c.x, 5, c.z}, {0, -1, 0}}, kMinT, BBox::kInf, h)) << c.name;
    // POV-Ray's heights are 16-bit levels: the last digits of its normals follow them.
    EXPECT_NEAR(h.normal.x, c.nx, 2e-5) << c.name << " on " << c.n << " at " << c.x;
    EXPECT_NEAR(h.normal.y, c.ny, 2e-5) << c.name << " on " << c.n << " at " << c.x;
    EXPECT_NEAR(h.normal.z, 0, 1e-9) << c.name;
    // The surface's own normal stays with the hit, for rays leaving it.
    EXPECT_NEAR(length(h.flat), 1, 1e-12) << c.name;
  }
}

}  // namespace
}  // namespace strale::shapes
