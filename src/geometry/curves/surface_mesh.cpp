#include "geometry/curves/surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geometry/curves/error.h"
#include "geometry/curves/sampling.h"
#include "geometry/curves/surface_ops.h"

namespace strale::curves {

TriangleMesh tessellate_surface(const NurbsSurface& surface, const std::vector<TrimLoop>& trims,
                                const MeshOptions& o) {
  surface.validate();
  if (!(o.tolerance > 0) || o.min_steps < 1 || o.max_steps < o.min_steps)
    throw CurveError("tessellate_surface: need tolerance > 0 and 1 <= min_steps <= max_steps");
  const BezierPatches bp = to_bezier_patches(surface);
  SamplingRule rule;
  rule.method = SamplingMethod::ObjectParametricError;
  rule.parametric_tolerance = o.tolerance;
  // Steps per patch column (u) and row (v): the largest any patch in it needs.
  std::vector<int> nu(bp.segments_u, o.min_steps), nv(bp.segments_v, o.min_steps);
  for (int r = 0; r < bp.segments_u; ++r)
    for (int s = 0; s < bp.segments_v; ++s) {
      const BezierPatch& p = bp.patches[r * bp.segments_v + s];
      // The second-difference bound is exact for polynomial patches; for rational ones scale
      // the tolerance by the spread of the weights, which covers the quotient's extra bend.
      double wmin = 1e300, wmax = 0;
      for (const Vec4& q : p.net) wmin = std::min(wmin, q.w), wmax = std::max(wmax, q.w);
      SamplingRule patch_rule = rule;
      patch_rule.parametric_tolerance = o.tolerance * wmin / wmax;
      int a, b;
      patch_steps(p.net, bp.degree_u + 1, bp.degree_v + 1, p.u1 - p.u0, p.v1 - p.v0, patch_rule, a,
                  b);
      nu[r] = std::clamp(a, nu[r], o.max_steps);
      nv[s] = std::clamp(b, nv[s], o.max_steps);
    }
  std::vector<double> us, vs;
  for (int r = 0; r < bp.segments_u; ++r) {
    const BezierPatch& p = bp.patches[r * bp.segments_v];
    for (int i = 0; i < nu[r]; ++i) us.push_back(p.u0 + (p.u1 - p.u0) * i / nu[r]);
  }
  us.push_back(bp.patches.back().u1);
  for (int s = 0; s < bp.segments_v; ++s) {
    const BezierPatch& p = bp.patches[s];
    for (int i = 0; i < nv[s]; ++i) vs.push_back(p.v0 + (p.v1 - p.v0) * i / nv[s]);
  }
  vs.push_back(bp.patches.back().v1);

  TriangleMesh mesh;
  const double u0 = us.front(), du = us.back() - u0, v0 = vs.front(), dv = vs.back() - v0;
  std::map<std::pair<double, double>, std::uint32_t> index;
  auto vertex = [&](double u, double v) {
    auto [it, fresh] = index.try_emplace({u, v}, static_cast<std::uint32_t>(mesh.positions.size()));
    if (fresh) {
      const SurfacePoint sp = surface.evaluate(u, v);
      mesh.positions.push_back(sp.position);
      mesh.normals.push_back(sp.normal);
      mesh.uvs.push_back({(u - u0) / du, (v - v0) / dv});
    }
    return it->second;
  };
  if (trims.empty()) {
    // The plain grid, two triangles per cell.
    std::vector<std::uint32_t> row_a, row_b;
    for (double u : us) row_a.push_back(vertex(u, vs[0]));
    for (size_t j = 1; j < vs.size(); ++j) {
      row_b.clear();
      for (double u : us) row_b.push_back(vertex(u, vs[j]));
      for (size_t i = 0; i + 1 < us.size(); ++i) {
        mesh.triangles.push_back({row_a[i], row_a[i + 1], row_b[i + 1]});
        mesh.triangles.push_back({row_a[i], row_b[i + 1], row_b[i]});
      }
      std::swap(row_a, row_b);
    }
    return mesh;
  }
  for (const UvTriangle& t : triangulate_trimmed(trims, us, vs))
    mesh.triangles.push_back(
        {vertex(t[0].x, t[0].y), vertex(t[1].x, t[1].y), vertex(t[2].x, t[2].y)});
  return mesh;
}

TrimLoop trim_loop_from_curve(const NurbsCurve& curve, int steps_per_span) {
  curve.validate();
  if (steps_per_span < 1) throw CurveError("trim_loop_from_curve: steps_per_span < 1");
  TrimLoop loop;
  const double b = curve.domain().second;
  std::vector<double> bps;
  for (int i = curve.degree; i <= curve.size(); ++i)
    if (bps.empty() || curve.knots[i] != bps.back()) bps.push_back(curve.knots[i]);
  for (size_t s = 0; s + 1 < bps.size(); ++s)
    for (int i = 0; i < steps_per_span; ++i) {
      const Vec3 p = curve.point(bps[s] + (bps[s + 1] - bps[s]) * i / steps_per_span);
      loop.push_back({p.x, p.y});
    }
  // A curve that does not close is closed by a straight edge back to its start.
  const Vec3 end = curve.point(b);
  const Vec2 e{end.x, end.y};
  if (!(std::fabs(e.x - loop.front().x) + std::fabs(e.y - loop.front().y) < 1e-12))
    loop.push_back(e);
  return loop;
}

}  // namespace strale::curves
