#include "geometry/curves/surface_ops.h"

#include "geometry/curves/curve_ops.h"

namespace strale::curves {

BezierPatches to_bezier_patches(const NurbsSurface& s) {
  // First every row (fixed u index) to Bezier form in v, then every column of those in u.
  const int pu = s.degree_u, pv = s.degree_v;
  std::vector<std::vector<BezierSegment>> rows(s.count_u);
  for (int i = 0; i < s.count_u; ++i) {
    NurbsCurve c;
    c.degree = pv;
    c.knots = s.knots_v;
    c.points.assign(s.points.begin() + static_cast<size_t>(i) * s.count_v,
                    s.points.begin() + static_cast<size_t>(i + 1) * s.count_v);
    rows[i] = to_bezier(c);
  }
  BezierPatches out;
  out.degree_u = pu;
  out.degree_v = pv;
  out.segments_v = static_cast<int>(rows[0].size());
  std::vector<std::vector<std::vector<BezierSegment>>> cols(out.segments_v);
  for (int sv = 0; sv < out.segments_v; ++sv) {
    cols[sv].resize(pv + 1);
    for (int j = 0; j <= pv; ++j) {
      NurbsCurve c;
      c.degree = pu;
      c.knots = s.knots_u;
      for (int i = 0; i < s.count_u; ++i) c.points.push_back(rows[i][sv].points[j]);
      cols[sv][j] = to_bezier(c);
    }
  }
  out.segments_u = static_cast<int>(cols[0][0].size());
  for (int su = 0; su < out.segments_u; ++su)
    for (int sv = 0; sv < out.segments_v; ++sv) {
      BezierPatch p;
      p.net.resize(static_cast<size_t>(pu + 1) * (pv + 1));
      for (int i = 0; i <= pu; ++i)
        for (int j = 0; j <= pv; ++j) p.net[i * (pv + 1) + j] = cols[sv][j][su].points[i];
      p.u0 = cols[sv][0][su].u0;
      p.u1 = cols[sv][0][su].u1;
      p.v0 = rows[0][sv].u0;
      p.v1 = rows[0][sv].u1;
      out.patches.push_back(std::move(p));
    }
  return out;
}

}  // namespace strale::curves
