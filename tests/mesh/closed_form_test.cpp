// Subdivision against formulas written out independently of the library: the lecture notes'
// valence-6 Loop masks, Loop's beta, the bicubic B-spline that a regular Catmull-Clark net
// converges to, and the topology invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/mesh/limit.h"
#include "geometry/mesh/loop_weights.h"
#include "geometry/mesh/operations.h"
#include "geometry/mesh/primitives.h"
#include "geometry/mesh/subdivide.h"

namespace strale::mesh {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 random_point(unsigned& s) {
  auto r = [&] {
    s = s * 1664525u + 1013904223u;
    return (s >> 8) / double(1 << 24) - 0.5;
  };
  return {r(), r(), r()};
}

// A fan of n triangles around vertex 0 (interior, valence n), rim vertices 1..n.
Mesh fan(int n, unsigned seed) {
  std::vector<Vec3> p;
  p.push_back(random_point(seed) * 0.1);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    p.push_back(Vec3(std::cos(a), 0, std::sin(a)) + random_point(seed) * 0.2);
  }
  std::vector<std::vector<Index>> f;
  for (int i = 0; i < n; ++i) f.push_back({0, Index(1 + (i + 1) % n), Index(1 + i)});
  return Mesh::from_faces(p, f);
}

TEST(ClosedForm, NotesValenceSixLoopMasks) {
  // Notes: P' = (10P + P1 + ... + P6) / 16 and Q_i = (3P + 3P_i + P_{i-1} + P_{i+1}) / 8.
  const Mesh m = fan(6, 7);
  const SubdivisionOptions o{Scheme::Loop, BoundaryRule::EdgeAndCorner};
  const Mesh c = subdivide_once(m, o);
  const auto& P = m.positions();
  Vec3 ring;
  for (int i = 1; i <= 6; ++i) ring += P[i];
  const Vec3 expect = (P[0] * 10.0 + ring) / 16.0;
  EXPECT_LT(length(c.position(0) - expect), 1e-15);
  for (int i = 1; i <= 6; ++i) {
    const int prev = i == 1 ? 6 : i - 1, next = i == 6 ? 1 : i + 1;
    const Vec3 q = (P[0] * 3.0 + P[i] * 3.0 + P[prev] + P[next]) / 8.0;
    const Index e = m.find_edge(0, Index(i));
    ASSERT_NE(e, kNone);
    EXPECT_LT(length(c.position(Index(m.num_vertices()) + e) - q), 1e-15) << "edge " << i;
  }
}

TEST(ClosedForm, LoopOriginalBetaEveryValence) {
  const SubdivisionOptions o{Scheme::Loop, BoundaryRule::EdgeAndCorner};
  for (int n = 3; n <= 13; ++n) {
    // Loop (1987): beta = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n.
    const double c = 3.0 / 8.0 + std::cos(2 * kPi / n) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / n;
    EXPECT_NEAR(loop_beta(n), beta, 1e-16) << n;
    const Mesh m = fan(n, 100 + n);
    const Mesh s = subdivide_once(m, o);
    Vec3 ring;
    for (int i = 1; i <= n; ++i) ring += m.position(Index(i));
    const Vec3 expect = m.position(0) * (1 - n * beta) + ring * beta;
    EXPECT_LT(length(s.position(0) - expect), 1e-14) << "valence " << n;
  }
  EXPECT_DOUBLE_EQ(loop_beta(3), 3.0 / 16.0);
}

TEST(ClosedForm, CatmullClarkRulesOnAnNgonFan) {
  // Catmull and Clark (1978): F = face centroids, E = (v + w + F1 + F2) / 4,
  // V' = (n-2)/n V + 1/n^2 sum(neighbours) + 1/n^2 sum(face points).
  for (int n = 3; n <= 7; ++n) {
    unsigned seed = 55 + n;
    std::vector<Vec3> p{random_point(seed) * 0.1};
    for (int i = 0; i < 2 * n; ++i) {
      const double a = kPi * i / n;
      p.push_back(Vec3(std::cos(a), 0, std::sin(a)) * (i % 2 ? 1.6 : 1.0) +
                  random_point(seed) * 0.2);
    }
    std::vector<std::vector<Index>> f;  // quads 0, spoke i, rim, spoke i+1
    for (int i = 0; i < n; ++i)
      f.push_back({0, Index(1 + (2 * i + 2) % (2 * n)), Index(1 + 2 * i + 1), Index(1 + 2 * i)});
    const Mesh m = Mesh::from_faces(p, f);
    const Mesh c = subdivide_once(m, {Scheme::CatmullClark, BoundaryRule::EdgeAndCorner});
    Vec3 se, sf;
    for (int i = 0; i < n; ++i) {
      se += p[1 + 2 * i];
      sf += (p[0] + p[1 + 2 * i] + p[2 + 2 * i] + p[1 + (2 * i + 2) % (2 * n)]) / 4.0;
    }
    const double dn = n;
    const Vec3 expect = p[0] * ((dn - 2) / dn) + se / (dn * dn) + sf / (dn * dn);
    EXPECT_LT(length(c.position(0) - expect), 1e-14) << n;
  }
}

// Uniform cubic B-spline basis as in the notes, B(t) for |t| <= 2.
double bspline(double t) {
  t = std::fabs(t);
  if (t >= 2) return 0;
  if (t >= 1) return (2 - t) * (2 - t) * (2 - t) / 6;
  const double u = 1 - t;
  return (1 + 3 * u + 3 * u * u - 3 * u * u * u) / 6;
}
double bspline_d(double t) {  // derivative
  const double s = t < 0 ? -1 : 1;
  t = std::fabs(t);
  if (t >= 2) return 0;
  if (t >= 1) return -s * (2 - t) * (2 - t) / 2;
  return s * (-2 * t + 1.5 * t * t);
}

TEST(ClosedForm, RegularCatmullClarkLimitIsBicubicBSpline) {
  // A torus-shaped regular net (every vertex valence 4, no boundary): the limit surface is the
  // periodic uniform bicubic B-spline of the control points.
  const int nu = 8, nv = 6;
  Mesh m = make_torus(nu, nv);
  unsigned seed = 99;
  for (Vec3& p : m.positions()) p += random_point(seed) * 0.05;
  auto ctrl = [&](int i, int j) {
    return m.position(Index(((i % nu + nu) % nu) * nv + ((j % nv + nv) % nv)));
  };
  auto surface = [&](double u, double v, Vec3* du, Vec3* dv) {
    Vec3 s, su, sv;
    for (int i = int(std::floor(u)) - 2; i <= int(std::floor(u)) + 2; ++i)
      for (int j = int(std::floor(v)) - 2; j <= int(std::floor(v)) + 2; ++j) {
        s += ctrl(i, j) * (bspline(u - i) * bspline(v - j));
        su += ctrl(i, j) * (bspline_d(u - i) * bspline(v - j));
        sv += ctrl(i, j) * (bspline(u - i) * bspline_d(v - j));
      }
    *du = su, *dv = sv;
    return s;
  };
  const SubdivisionOptions o{Scheme::CatmullClark, BoundaryRule::EdgeAndCorner};
  // Parameters of every vertex, followed through the refinement: vertex points keep theirs,
  // edge points take the midpoint, face points the centre (in the periodic domain).
  std::vector<std::pair<double, double>> uv;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) uv.emplace_back(i, j);
  auto mid = [](double a, double b, double period) {
    if (std::fabs(a - b) > period / 2) (a < b ? a : b) += period;
    return (a + b) / 2;
  };
  Mesh level = m;
  for (int l = 0; l <= 3; ++l) {
    if (l > 0) {
      const Mesh& parent = level;
      std::vector<std::pair<double, double>> next = uv;
      for (Index e = 0; e < parent.num_edges(); ++e) {
        auto a = uv[parent.edge_vertex(e, 0)], b = uv[parent.edge_vertex(e, 1)];
        next.emplace_back(mid(a.first, b.first, nu), mid(a.second, b.second, nv));
      }
      for (Index f = 0; f < parent.num_faces(); ++f) {
        auto fv = parent.face_vertices(f);
        auto a = uv[fv[0]], c = uv[fv[2]];
        next.emplace_back(mid(a.first, c.first, nu), mid(a.second, c.second, nv));
      }
      level = subdivide_once(parent, o);
      uv = std::move(next);
    }
    const LimitSurface lim = limit_surface(level, o);
    double worst = 0, worst_n = 0;
    for (Index v = 0; v < level.num_vertices(); ++v) {
      Vec3 du, dv;
      const Vec3 s = surface(uv[v].first, uv[v].second, &du, &dv);
      worst = std::max(worst, length(lim.positions[v] - s));
      // The torus's u runs with decreasing angle about y and v around the tube: outward is
      // du x dv for our face order.
      worst_n = std::max(worst_n, length(lim.normals[v] - math::normalize(cross(du, dv))));
    }
    EXPECT_LT(worst, 1e-13) << "level " << l;
    EXPECT_LT(worst_n, 1e-12) << "level " << l;
  }
}

TEST(ClosedForm, EulerCharacteristicKeptAtEveryLevel) {
  struct Case {
    Mesh mesh;
    Scheme scheme;
    long euler;
  };
  std::vector<Case> cases;
  cases.push_back({make_cube(), Scheme::CatmullClark, 2});
  cases.push_back({make_cylinder(5), Scheme::CatmullClark, 2});
  cases.push_back({make_torus(5, 4), Scheme::CatmullClark, 0});
  cases.push_back({make_grid(3, 2), Scheme::CatmullClark, 1});
  cases.push_back({make_icosahedron(), Scheme::Loop, 2});
  cases.push_back({triangulate(make_torus(5, 4)), Scheme::Loop, 0});
  cases.push_back({triangulate(make_grid(2, 2)), Scheme::Loop, 1});
  for (const Case& c : cases) {
    Mesh m = c.mesh;
    EXPECT_EQ(m.stats().euler, c.euler);
    for (int l = 1; l <= 4; ++l) {
      const std::size_t f = m.num_faces(), e = m.num_edges(), h = m.num_halfedges();
      m = subdivide_once(m, {c.scheme, BoundaryRule::EdgeAndCorner});
      const MeshStats s = m.stats();
      EXPECT_EQ(s.euler, c.euler) << "level " << l;
      // Counts the schemes imply: Catmull-Clark one quad per corner, Loop four per triangle.
      EXPECT_EQ(s.faces, c.scheme == Scheme::Loop ? 4 * f : h);
      EXPECT_EQ(s.edges, c.scheme == Scheme::Loop ? 2 * e + 3 * f : 2 * e + h);
    }
  }
}

TEST(ClosedForm, CreaseCurveIsCubicBSplineAndCornersStay) {
  // An infinitely sharp crease follows the cubic B-spline rules (midpoint method with M = 8:
  // (P_{i-1} + 6 P_i + P_{i+1}) / 8 and midpoints), and a boundary corner does not move.
  Mesh g = make_grid(4, 4);
  unsigned seed = 4;
  for (Vec3& p : g.positions()) p += random_point(seed) * 0.1;
  for (int i = 0; i < 4; ++i) {
    const Index e = g.find_edge(Index(10 + i), Index(11 + i));
    g.set_edge_sharpness(e, kInfiniteSharpness);
  }
  for (Scheme s : {Scheme::CatmullClark}) {
    const Mesh c = subdivide_once(g, {s, BoundaryRule::EdgeAndCorner});
    for (int i = 11; i <= 13; ++i) {
      const Vec3 expect = (g.position(i - 1) + g.position(i) * 6.0 + g.position(i + 1)) / 8.0;
      EXPECT_LT(length(c.position(i) - expect), 1e-15);
    }
    const Index e = g.find_edge(11, 12);
    EXPECT_LT(
        length(c.position(Index(g.num_vertices()) + e) - (g.position(11) + g.position(12)) / 2.0),
        1e-15);
    EXPECT_EQ(c.position(0), g.position(0));  // a corner
    EXPECT_EQ(c.position(4), g.position(4));
  }
}

}  // namespace
}  // namespace strale::mesh
