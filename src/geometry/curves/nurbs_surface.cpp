#include "geometry/curves/nurbs_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/curves/basis.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"

namespace strale::curves {

NurbsSurface NurbsSurface::make(int degree_u, int degree_v, std::vector<double> knots_u,
                                std::vector<double> knots_v, int count_u, int count_v,
                                std::span<const Vec3> points, std::span<const double> weights) {
  if (count_u < 0 || count_v < 0 ||
      points.size() != static_cast<size_t>(count_u) * static_cast<size_t>(count_v))
    throw CurveError("surface: " + std::to_string(points.size()) + " control points != " +
                     std::to_string(count_u) + " x " + std::to_string(count_v));
  if (!weights.empty() && weights.size() != points.size())
    throw CurveError("surface: weight count " + std::to_string(weights.size()) +
                     " != point count " + std::to_string(points.size()));
  NurbsSurface s;
  s.degree_u = degree_u;
  s.degree_v = degree_v;
  s.count_u = count_u;
  s.count_v = count_v;
  s.knots_u = std::move(knots_u);
  s.knots_v = std::move(knots_v);
  s.points.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    s.points[i] = {points[i].x * w, points[i].y * w, points[i].z * w, w};
  }
  s.validate();
  return s;
}

void NurbsSurface::validate() const {
  if (degree_u < 0 || degree_v < 0) throw CurveError("surface: degree < 0 (order < 1)");
  validate_knots(knots_u, count_u, degree_u + 1, "u knots");
  validate_knots(knots_v, count_v, degree_v + 1, "v knots");
  if (points.size() != static_cast<size_t>(count_u) * count_v)
    throw CurveError("surface: control point count does not match count_u x count_v");
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec4& p = points[i];
    const std::string where = "surface control point (" + std::to_string(i / count_v) + ", " +
                              std::to_string(i % count_v) + ")";
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w))
      throw CurveError(where + " is not finite");
    if (p.w <= 0) throw CurveError(where + " has weight <= 0");
  }
}

Vec4 NurbsSurface::point_h(double u, double v) const {
  const auto [u0, u1] = domain_u();
  const auto [v0, v1] = domain_v();
  u = std::clamp(u, u0, u1);
  v = std::clamp(v, v0, v1);
  const int su = find_span(knots_u, degree_u, count_u, u);
  const int sv = find_span(knots_v, degree_v, count_v, v);
  double nu[kMaxOrder], nv[kMaxOrder];
  basis_functions(knots_u, su, degree_u, u, nu);
  basis_functions(knots_v, sv, degree_v, v, nv);
  Vec4 r;
  for (int i = 0; i <= degree_u; ++i) {
    const Vec4* row = &points[static_cast<size_t>(su - degree_u + i) * count_v + sv - degree_v];
    Vec4 t;
    for (int j = 0; j <= degree_v; ++j) t += row[j] * nv[j];
    r += t * nu[i];
  }
  return r;
}

namespace {

// Position and first partials, without the normal.
SurfacePoint partials(const NurbsSurface& s, double u, double v) {
  const int su = find_span(s.knots_u, s.degree_u, s.count_u, u);
  const int sv = find_span(s.knots_v, s.degree_v, s.count_v, v);
  const int wu = kMaxOrder, wv = kMaxOrder;  // row 0: values, row 1: first derivatives
  double du[2 * kMaxOrder], dv[2 * kMaxOrder];
  basis_first_derivatives(s.knots_u, su, s.degree_u, u, du, du + wu);
  basis_first_derivatives(s.knots_v, sv, s.degree_v, v, dv, dv + wv);
  Vec4 a, au, av;  // homogeneous point and its partials
  for (int i = 0; i <= s.degree_u; ++i) {
    const Vec4* row =
        &s.points[static_cast<size_t>(su - s.degree_u + i) * s.count_v + sv - s.degree_v];
    Vec4 t, tv;
    for (int j = 0; j <= s.degree_v; ++j) {
      t += row[j] * dv[j];
      tv += row[j] * dv[wv + j];
    }
    a += t * du[i];
    au += t * du[wu + i];
    av += tv * du[i];
  }
  SurfacePoint sp;
  sp.position = a.project();
  sp.du = (au.xyz() - sp.position * au.w) / a.w;
  sp.dv = (av.xyz() - sp.position * av.w) / a.w;
  return sp;
}

bool degenerate(const Vec3& du, const Vec3& dv) {
  const double scale = math::length(du) * math::length(dv);
  return scale == 0 || math::length(math::cross(du, dv)) <= 1e-12 * scale;
}

}  // namespace

SurfacePoint NurbsSurface::evaluate(double u, double v) const {
  const auto [u0, u1] = domain_u();
  const auto [v0, v1] = domain_v();
  u = std::clamp(u, u0, u1);
  v = std::clamp(v, v0, v1);
  SurfacePoint sp = partials(*this, u, v);
  Vec3 n = math::cross(sp.du, sp.dv);
  if (degenerate(sp.du, sp.dv)) {
    // A pole or a collapsed edge: take the normal a little way inside the domain.
    const double eu = (u1 - u0) * 1e-6, ev = (v1 - v0) * 1e-6;
    const double uu = u + eu <= u1 ? u + eu : u - eu;
    const double vv = v + ev <= v1 ? v + ev : v - ev;
    const SurfacePoint inner = partials(*this, uu, vv);
    n = math::cross(inner.du, inner.dv);
  }
  sp.normal = math::normalize(n);
  return sp;
}

}  // namespace strale::curves
