#include "geometry/curves/sampling.h"

#include <algorithm>
#include <cmath>

namespace strale::curves {

namespace {

bool object_space(SamplingMethod m) {
  return m == SamplingMethod::ObjectPathLength || m == SamplingMethod::ObjectParametricError;
}

bool path_length(SamplingMethod m) {
  return m == SamplingMethod::PathLength || m == SamplingMethod::ObjectPathLength;
}

double tolerance(const SamplingRule& r) {
  return path_length(r.method) ? r.sampling_tolerance : r.parametric_tolerance;
}

Vec4 transform(const double* m, const Vec4& p) {
  return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3] * p.w,
          m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7] * p.w,
          m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11] * p.w,
          m[12] * p.x + m[13] * p.y + m[14] * p.z + m[15] * p.w};
}

// Projects transformed points to Cartesian; false if a weight is not positive (the control
// polygon crosses infinity and derivative bounds mean nothing).
bool project(const std::vector<Vec4>& h, std::vector<math::Vec3>& out) {
  out.resize(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    if (!(h[i].w > 0)) return false;
    out[i] = h[i].project();
  }
  return true;
}

// Bound on the k-th derivative (k = 1, 2) of a Bezier curve of these points over `range`:
// the largest k-th forward difference times p!/(p-k)! / range^k.
double derivative_bound(const std::vector<math::Vec3>& p, int k, double range) {
  const int n = static_cast<int>(p.size());
  if (n <= k) return 0;
  double best = 0;
  for (int i = 0; i + k < n; ++i) {
    const math::Vec3 d = k == 1 ? p[i + 1] - p[i] : p[i + 2] - p[i + 1] * 2 + p[i];
    best = std::max(best, math::length_squared(d));
  }
  double fac = 1;
  for (int t = n - 1; t > n - 1 - k; --t) fac *= t / range;
  return fac * std::sqrt(best);
}

// Step size GLU derives from a bound d: tol / d for path length, sqrt(8 tol / d) for the
// parametric error (the chord-height bound of a curve with second derivative <= d).
double step_from_bound(const SamplingRule& r, double d, double range) {
  if (!(d > 0)) return range;
  return path_length(r.method) ? tolerance(r) / d : std::sqrt(8 * tolerance(r) / d);
}

double domain_step(double rate, double range) {
  return rate >= 1 ? range / rate : range;
}

void split_bezier(const std::vector<Vec4>& p, std::vector<Vec4>& lo, std::vector<Vec4>& hi) {
  std::vector<Vec4> t = p;
  const size_t n = p.size();
  lo.resize(n);
  hi.resize(n);
  for (size_t level = 0; level < n; ++level) {
    lo[level] = t[0];
    hi[n - 1 - level] = t[n - 1 - level];
    for (size_t i = 0; i + 1 < n - level; ++i) t[i] = (t[i] + t[i + 1]) * 0.5;
  }
}

void curve_pieces_rec(const std::vector<Vec4>& screen, double u0, double u1,
                      const SamplingRule& rule, int depth, std::vector<CurvePiece>& out) {
  const double range = u1 - u0;
  double step, min_step;
  std::vector<math::Vec3> cart;
  const bool fixed_rate = rule.mesa_quirks && object_space(rule.method);
  if (rule.method == SamplingMethod::DomainDistance || fixed_rate || !project(screen, cart)) {
    step = min_step = domain_step(
        rule.u_step * (rule.method == SamplingMethod::DomainDistance ? range : 1.0), range);
  } else {
    const int k = path_length(rule.method) ? 1 : 2;
    step = step_from_bound(rule, derivative_bound(cart, k, range), range);
    min_step = rule.u_step > 0 ? range / rule.u_step : 0;
  }
  if (step < min_step && depth > 0) {
    std::vector<Vec4> lo, hi;
    split_bezier(screen, lo, hi);
    const double mid = (u0 + u1) * 0.5;
    curve_pieces_rec(lo, u0, mid, rule, depth - 1, out);
    curve_pieces_rec(hi, mid, u1, rule, depth - 1, out);
    return;
  }
  if (step < min_step && rule.mesa_quirks) {
    out.push_back({u0, u1, 1});
    return;
  }
  // Cap the count so a zero tolerance cannot make the tessellator run away.
  const double n = std::min(range / step, 1.0e6);
  out.push_back({u0, u1, 1 + static_cast<int>(n)});
}

}  // namespace

void load_sampling_matrices(SamplingRule& rule, const float model[16], const float proj[16],
                            const int viewport[4]) {
  // GL arrays are column-major: element (row r, col c) is a[c * 4 + r]. clip = P * M * p.
  double pm[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += double(proj[k * 4 + r]) * double(model[c * 4 + k]);
      pm[r][c] = s;
    }
  const double sx = 0.5 * viewport[2], sy = 0.5 * viewport[3];
  for (int c = 0; c < 4; ++c) {
    rule.matrix[0 * 4 + c] = pm[0][c] * sx;
    rule.matrix[1 * 4 + c] = pm[1][c] * sy;
    rule.matrix[2 * 4 + c] = 0;
    rule.matrix[3 * 4 + c] = pm[3][c];
  }
}

void curve_pieces(const std::vector<Vec4>& bezier, double u0, double u1, const SamplingRule& rule,
                  std::vector<CurvePiece>& out) {
  static const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const double* m = object_space(rule.method) ? identity : rule.matrix;
  std::vector<Vec4> screen(bezier.size());
  for (size_t i = 0; i < bezier.size(); ++i) screen[i] = transform(m, bezier[i]);
  if (rule.mesa_quirks && !path_length(rule.method)) {
    // Mesa's curves read the sampling tolerance for the parametric error too.
    SamplingRule mesa = rule;
    mesa.parametric_tolerance = rule.sampling_tolerance;
    curve_pieces_rec(screen, u0, u1, mesa, rule.max_subdivisions, out);
    return;
  }
  curve_pieces_rec(screen, u0, u1, rule, rule.max_subdivisions, out);
}

void patch_steps(const std::vector<Vec4>& net, int order_u, int order_v, double ru, double rv,
                 const SamplingRule& rule, int& nu, int& nv) {
  if (rule.method == SamplingMethod::DomainDistance) {
    nu = std::max(1, static_cast<int>(rule.u_step * ru));
    nv = std::max(1, static_cast<int>(rule.v_step * rv));
    return;
  }
  static const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const double* m = object_space(rule.method) ? identity : rule.matrix;
  std::vector<Vec4> screen(net.size());
  for (size_t i = 0; i < net.size(); ++i) screen[i] = transform(m, net[i]);
  std::vector<math::Vec3> cart;
  const int k = path_length(rule.method) ? 1 : 2;
  double du = 0, dv = 0;
  const bool projected = project(screen, cart);
  if (projected) {
    std::vector<math::Vec3> line;
    for (int j = 0; j < order_v; ++j) {  // rows along u
      line.clear();
      for (int i = 0; i < order_u; ++i) line.push_back(cart[i * order_v + j]);
      du = std::max(du, derivative_bound(line, k, ru));
    }
    for (int i = 0; i < order_u; ++i) {  // columns along v
      line.assign(cart.begin() + i * order_v, cart.begin() + (i + 1) * order_v);
      dv = std::max(dv, derivative_bound(line, k, rv));
    }
  }
  double su, sv;
  if (k == 1) {
    su = step_from_bound(rule, du, ru);
    sv = step_from_bound(rule, dv, rv);
  } else {
    // A flat triangle of sides hu, hv is off the surface by at most
    // (hu^2 |S_uu| + hv^2 |S_vv|) / 8 + hu hv |S_uv| / 4: give each term a third.
    SamplingRule third = rule;
    third.parametric_tolerance = rule.parametric_tolerance / 3;
    su = step_from_bound(third, du, ru);
    sv = step_from_bound(third, dv, rv);
    double duv = 0;  // bound on the mixed partial from the net's twist vectors
    if (projected && order_u > 1 && order_v > 1) {
      for (int i = 0; i + 1 < order_u; ++i)
        for (int j = 0; j + 1 < order_v; ++j) {
          const math::Vec3 t = cart[(i + 1) * order_v + j + 1] - cart[(i + 1) * order_v + j] -
                               cart[i * order_v + j + 1] + cart[i * order_v + j];
          duv = std::max(duv, math::length(t));
        }
      duv *= (order_u - 1) * (order_v - 1) / (ru * rv);
    }
    const double limit = 4 * third.parametric_tolerance;  // hu hv duv <= 4 tol / 3
    if (duv > 0 && su * sv * duv > limit) {
      const double scale = std::sqrt(limit / (su * sv * duv));
      su *= scale;
      sv *= scale;
    }
  }
  // Enough steps to meet the bound, at least one per patch, capped against runaway input.
  auto count = [](double range, double step) {
    return std::max(1, static_cast<int>(std::min(std::ceil(range / step - 1e-9), 4096.0)));
  };
  nu = count(ru, su);
  nv = count(rv, sv);
}

}  // namespace strale::curves
