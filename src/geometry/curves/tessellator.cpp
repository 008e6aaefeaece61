#include "geometry/curves/tessellator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/curves/bernstein.h"
#include "geometry/curves/curve_ops.h"
#include "geometry/curves/error.h"
#include "geometry/curves/surface_ops.h"

namespace strale::curves {

namespace {

const char* state_name(int s) {
  static const char* names[] = {"outside any curve or surface", "inside begin_curve",
                                "inside begin_surface", "inside begin_trim"};
  return names[s];
}

std::vector<double> read_knots(int count, const float* knots) {
  if (count < 0) throw CurveError("knot count " + std::to_string(count) + " < 0");
  if (count > 0 && knots == nullptr) throw CurveError("knot array is null");
  return std::vector<double>(knots, knots + count);
}

// Reads `n` points of `coords` floats (3 or 4, or trim 2 or 3) into homogeneous form.
std::vector<Vec4> read_points(int n, const float* ctl, int stride, int coords, bool rational,
                              const char* what) {
  if (n > 0 && ctl == nullptr) throw CurveError(std::string(what) + ": control array is null");
  if (stride < coords)
    throw CurveError(std::string(what) + ": stride " + std::to_string(stride) +
                     " is smaller than the " + std::to_string(coords) + " coordinates per point");
  std::vector<Vec4> pts(std::max(n, 0));
  for (int i = 0; i < n; ++i) {
    const float* p = ctl + static_cast<size_t>(i) * stride;
    if (coords == 2 || (coords == 3 && rational))
      pts[i] = {p[0], p[1], 0, coords == 3 ? p[2] : 1.0f};
    else
      pts[i] = {p[0], p[1], p[2], rational ? p[3] : 1.0f};
  }
  return pts;
}

// Steps for a trim curve's Bezier segment: chords within `tol` of the curve in the parameter
// plane, from the second differences of its (projected) control points.
int trim_steps(const BezierSegment& s, double tol) {
  const int p = static_cast<int>(s.points.size()) - 1;
  double d2 = 0;
  for (int i = 0; i + 2 <= p; ++i) {
    const Vec3 d =
        s.points[i + 2].project() - s.points[i + 1].project() * 2 + s.points[i].project();
    d2 = std::max(d2, math::length(d));
  }
  d2 *= p * (p - 1);
  const double n = std::ceil(std::sqrt(d2 / (8 * tol)));
  return std::clamp(static_cast<int>(n), 1, 1024);
}

}  // namespace

void NurbsRenderer::require(State s, const char* call) const {
  if (state_ != s)
    throw CurveError(std::string(call) + " called " + state_name(static_cast<int>(state_)) +
                     " (expected " + state_name(static_cast<int>(s)) + ")");
}

void NurbsRenderer::set_property(unsigned property, float value) {
  if (!std::isfinite(value)) throw CurveError("nurbs property value is not finite");
  switch (property) {
    case kGluSamplingTolerance:
      if (value <= 0) throw CurveError("GLU_SAMPLING_TOLERANCE must be > 0");
      rule_.sampling_tolerance = value;
      break;
    case kGluParametricTolerance:
      if (value <= 0) throw CurveError("GLU_PARAMETRIC_TOLERANCE must be > 0");
      rule_.parametric_tolerance = value;
      break;
    case kGluUStep:
      if (value <= 0) throw CurveError("GLU_U_STEP must be > 0");
      rule_.u_step = value;
      break;
    case kGluVStep:
      if (value <= 0) throw CurveError("GLU_V_STEP must be > 0");
      rule_.v_step = value;
      break;
    case kGluSamplingMethod:
      switch (static_cast<unsigned>(value)) {
        case kGluPathLength:
          rule_.method = SamplingMethod::PathLength;
          break;
        case kGluParametricError:
          rule_.method = SamplingMethod::ParametricError;
          break;
        case kGluDomainDistance:
          rule_.method = SamplingMethod::DomainDistance;
          break;
        case kGluObjectPathLength:
          rule_.method = SamplingMethod::ObjectPathLength;
          break;
        case kGluObjectParametricError:
          rule_.method = SamplingMethod::ObjectParametricError;
          break;
        default:
          throw CurveError("unknown GLU_SAMPLING_METHOD " + std::to_string(value));
      }
      break;
    case kGluAutoLoadMatrix:
      if (value != 0)
        throw CurveError("GLU_AUTO_LOAD_MATRIX needs GL state; load sampling matrices instead");
      break;
    case kGluNurbsMode:
      if (static_cast<unsigned>(value) != kGluNurbsTessellator)
        throw CurveError("only GLU_NURBS_TESSELLATOR mode exists here");
      break;
    case kGluCulling:
    case kGluDisplayMode:
      break;  // accepted, no effect: everything is emitted, filled
    default:
      throw CurveError("unknown nurbs property " + std::to_string(property));
  }
}

float NurbsRenderer::get_property(unsigned property) const {
  switch (property) {
    case kGluSamplingTolerance:
      return static_cast<float>(rule_.sampling_tolerance);
    case kGluParametricTolerance:
      return static_cast<float>(rule_.parametric_tolerance);
    case kGluUStep:
      return static_cast<float>(rule_.u_step);
    case kGluVStep:
      return static_cast<float>(rule_.v_step);
    case kGluSamplingMethod: {
      static const unsigned m[] = {kGluPathLength, kGluParametricError, kGluDomainDistance,
                                   kGluObjectPathLength, kGluObjectParametricError};
      return static_cast<float>(m[static_cast<int>(rule_.method)]);
    }
    case kGluAutoLoadMatrix:
      return 0;
    case kGluNurbsMode:
      return static_cast<float>(kGluNurbsTessellator);
    default:
      throw CurveError("unknown nurbs property " + std::to_string(property));
  }
}

void NurbsRenderer::load_sampling_matrices(const float model[16], const float proj[16],
                                           const int viewport[4]) {
  curves::load_sampling_matrices(rule_, model, proj, viewport);
}

void NurbsRenderer::begin_curve() {
  require(State::Idle, "begin_curve");
  state_ = State::Curve;
  curves_.clear();
}

void NurbsRenderer::nurbs_curve(int knot_count, const float* knots, int stride, const float* ctl,
                                int order, unsigned type) {
  if (state_ == State::Trim) {
    if (type != kMap1Trim2 && type != kMap1Trim3)
      throw CurveError("nurbs_curve in a trim needs GLU_MAP1_TRIM_2 or GLU_MAP1_TRIM_3");
    const bool rational = type == kMap1Trim3;
    const int n = knot_count - order;
    if (order < 1) throw CurveError("trim curve: order " + std::to_string(order) + " < 1");
    NurbsCurve c = NurbsCurve::make_homogeneous(
        order - 1, read_knots(knot_count, knots),
        read_points(n, ctl, stride, rational ? 3 : 2, rational, "trim curve"));
    // A ten-thousandth of the surface's domain (GLU leaves the trim sampling to the
    // implementation).
    double size = 1;
    if (have_surface_) {
      const auto [u0, u1] = surface_.domain_u();
      const auto [v0, v1] = surface_.domain_v();
      size = std::max(u1 - u0, v1 - v0);
    }
    for (const BezierSegment& s : to_bezier(c)) {
      const int steps = trim_steps(s, 1e-4 * size);
      // Skip the first point when it continues the loop.
      for (int i = current_loop_.empty() ? 0 : 1; i <= steps; ++i) {
        const Vec3 p = c.point(s.u0 + (s.u1 - s.u0) * i / steps);
        current_loop_.push_back({p.x, p.y});
      }
    }
    return;
  }
  require(State::Curve, "nurbs_curve");
  if (type != kMap1Vertex3 && type != kMap1Vertex4)
    throw CurveError("nurbs_curve: type must be GL_MAP1_VERTEX_3 or GL_MAP1_VERTEX_4");
  if (order < 1) throw CurveError("nurbs_curve: order " + std::to_string(order) + " < 1");
  const bool rational = type == kMap1Vertex4;
  const int n = knot_count - order;
  if (n < 0)
    throw CurveError("nurbs_curve: knot count " + std::to_string(knot_count) +
                     " is less than the order " + std::to_string(order));
  NurbsCurve c = NurbsCurve::make_homogeneous(
      order - 1, read_knots(knot_count, knots),
      read_points(n, ctl, stride, rational ? 4 : 3, rational, "nurbs_curve"));
  curves_.emplace_back(std::move(c), rational);
}

void NurbsRenderer::end_curve() {
  require(State::Curve, "end_curve");
  state_ = State::Idle;
  // GLU hands affine vertices; Mesa hands a rational curve's vertices homogeneous.
  for (const auto& [c, rational] : curves_) emit_curve(c, rational && rule_.mesa_quirks);
  curves_.clear();
}

void NurbsRenderer::emit_curve(const NurbsCurve& c, bool homogeneous) {
  // Each Bezier segment goes to power form once, c_k = C(p,k) sum_i (-1)^(k-i) C(k,i) P_i,
  // so a vertex costs one Horner pass: no span search, no basis functions.
  const int p = c.degree;
  std::vector<CurvePiece> pieces;
  Vec4 coef[kMaxOrder];
  float v[4];
  for (const BezierSegment& s : to_bezier(c)) {
    double binom_pk = 1;  // C(p, k)
    for (int k = 0; k <= p; ++k) {
      if (k > 0) binom_pk = binom_pk * (p - k + 1) / k;
      Vec4 sum;
      double binom_ki = 1;  // C(k, i)
      for (int i = 0; i <= k; ++i) {
        if (i > 0) binom_ki = binom_ki * (k - i + 1) / i;
        sum += s.points[i] * (((k - i) % 2 ? -1.0 : 1.0) * binom_ki);
      }
      coef[k] = sum * binom_pk;
    }
    pieces.clear();
    curve_pieces(s.points, s.u0, s.u1, rule_, pieces);
    const double inv = 1.0 / (s.u1 - s.u0);
    for (const CurvePiece& piece : pieces) {
      if (begin_) begin_(Primitive::LineStrip);
      const double du = (piece.u1 - piece.u0) / piece.steps;
      for (int i = 0; i <= piece.steps; ++i) {
        const double u = i == piece.steps ? piece.u1 : piece.u0 + du * i;
        const double t = (u - s.u0) * inv;
        Vec4 h = coef[p];
        for (int k = p - 1; k >= 0; --k) h = h * t + coef[k];
        if (homogeneous) {
          v[0] = float(h.x), v[1] = float(h.y), v[2] = float(h.z), v[3] = float(h.w);
        } else {
          const double iw = 1.0 / h.w;
          v[0] = float(h.x * iw), v[1] = float(h.y * iw), v[2] = float(h.z * iw);
        }
        if (vertex_) vertex_(v, homogeneous ? 4 : 3);
      }
      if (end_) end_();
    }
  }
}

void NurbsRenderer::begin_surface() {
  require(State::Idle, "begin_surface");
  state_ = State::Surface;
  have_surface_ = false;
  loops_.clear();
}

void NurbsRenderer::nurbs_surface(int s_knot_count, const float* s_knots, int t_knot_count,
                                  const float* t_knots, int s_stride, int t_stride,
                                  const float* ctl, int s_order, int t_order, unsigned type) {
  require(State::Surface, "nurbs_surface");
  if (type != kMap2Vertex3 && type != kMap2Vertex4)
    throw CurveError("nurbs_surface: type must be GL_MAP2_VERTEX_3 or GL_MAP2_VERTEX_4");
  if (s_order < 1 || t_order < 1) throw CurveError("nurbs_surface: order < 1");
  const int ns = s_knot_count - s_order, nt = t_knot_count - t_order;
  if (ns < 0 || nt < 0) throw CurveError("nurbs_surface: knot count less than the order");
  const bool rational = type == kMap2Vertex4;
  const int coords = rational ? 4 : 3;
  if (s_stride < coords || t_stride < coords)
    throw CurveError("nurbs_surface: stride smaller than the coordinates per point");
  if (ctl == nullptr) throw CurveError("nurbs_surface: control array is null");
  NurbsSurface s;
  s.degree_u = s_order - 1;
  s.degree_v = t_order - 1;
  s.count_u = ns;
  s.count_v = nt;
  s.knots_u = read_knots(s_knot_count, s_knots);
  s.knots_v = read_knots(t_knot_count, t_knots);
  s.points.resize(static_cast<size_t>(ns) * nt);
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < nt; ++j) {
      const float* p = ctl + static_cast<size_t>(i) * s_stride + static_cast<size_t>(j) * t_stride;
      s.points[static_cast<size_t>(i) * nt + j] = {p[0], p[1], p[2], rational ? p[3] : 1.0f};
    }
  s.validate();
  surface_ = std::move(s);
  have_surface_ = true;
}

void NurbsRenderer::begin_trim() {
  require(State::Surface, "begin_trim");
  state_ = State::Trim;
  current_loop_.clear();
}

void NurbsRenderer::pwl_curve(int count, const float* data, int stride, unsigned type) {
  require(State::Trim, "pwl_curve");
  if (type != kMap1Trim2 && type != kMap1Trim3)
    throw CurveError("pwl_curve: type must be GLU_MAP1_TRIM_2 or GLU_MAP1_TRIM_3");
  if (count < 2) throw CurveError("pwl_curve: " + std::to_string(count) + " points (need 2)");
  const bool rational = type == kMap1Trim3;
  for (const Vec4& p : read_points(count, data, stride, rational ? 3 : 2, rational, "pwl_curve")) {
    if (!(p.w > 0) || !std::isfinite(p.x) || !std::isfinite(p.y))
      throw CurveError("pwl_curve: bad point");
    const Vec2 q{p.x / p.w, p.y / p.w};
    if (current_loop_.empty() || !(current_loop_.back() == q)) current_loop_.push_back(q);
  }
}

void NurbsRenderer::end_trim() {
  require(State::Trim, "end_trim");
  state_ = State::Surface;
  if (current_loop_.size() >= 2) {
    const Vec2 d = current_loop_.front() - current_loop_.back();
    if (std::fabs(d.x) + std::fabs(d.y) > 1e-5)
      throw CurveError("end_trim: trimming loop is not closed");
    current_loop_.pop_back();
  }
  if (current_loop_.size() >= 3) loops_.push_back(current_loop_);
  current_loop_.clear();
}

void PatchGrid::evaluate(const BezierPatch& p, int pu, int pv, int nu_, int nv_) {
  nu = nu_;
  nv = nv_;
  const int ou = pu + 1, ov = pv + 1;
  const size_t n = static_cast<size_t>(nu + 1) * (nv + 1);
  h.resize(n);
  normal.resize(n);
  // Contract the net in v first: for each v line, the columns' points and v-derivatives.
  std::vector<Vec4> col(static_cast<size_t>(ou) * (nv + 1)), col_v(col.size());
  double b[kMaxOrder], db[kMaxOrder];
  for (int j = 0; j <= nv; ++j) {
    bernstein(pv, static_cast<double>(j) / nv, b, db);
    for (int a = 0; a < ou; ++a) {
      Vec4 s, sv;
      const Vec4* row = &p.net[static_cast<size_t>(a) * ov];
      for (int c = 0; c < ov; ++c) {
        s += row[c] * b[c];
        sv += row[c] * db[c];
      }
      col[static_cast<size_t>(j) * ou + a] = s;
      col_v[static_cast<size_t>(j) * ou + a] = sv;
    }
  }
  for (int i = 0; i <= nu; ++i) {
    bernstein(pu, static_cast<double>(i) / nu, b, db);
    for (int j = 0; j <= nv; ++j) {
      const Vec4* c = &col[static_cast<size_t>(j) * ou];
      const Vec4* cv = &col_v[static_cast<size_t>(j) * ou];
      Vec4 a, au, av;
      for (int k = 0; k < ou; ++k) {
        a += c[k] * b[k];
        au += c[k] * db[k];
        av += cv[k] * b[k];
      }
      // Rational quotient rule; the partials' scale (1 / range) does not change the normal.
      const Vec3 pos = a.project();
      const Vec3 du = au.xyz() - pos * au.w, dv = av.xyz() - pos * av.w;
      Vec3 nrm = math::cross(du, dv);
      if (math::length(nrm) <= 1e-12 * math::length(du) * math::length(dv)) nrm = {};
      const size_t at = static_cast<size_t>(i) * (nv + 1) + j;
      h[at] = a;
      normal[at] = nrm;  // normalised (or replaced at a pole) below
    }
  }
  // Degenerate normals (poles, collapsed edges): borrow the nearest good one in the grid.
  for (size_t at = 0; at < n; ++at) {
    const double l = math::length(normal[at]);
    if (l > 0) {
      normal[at] = normal[at] / l;
      continue;
    }
    const int i = static_cast<int>(at / (nv + 1)), j = static_cast<int>(at % (nv + 1));
    const int ii = i == nu ? i - 1 : i + 1, jj = j == nv ? j - 1 : j + 1;
    const Vec3 alt = normal[static_cast<size_t>(ii) * (nv + 1) + jj];
    normal[at] = math::normalize(alt);
  }
}

void NurbsRenderer::emit_grid_vertex(const PatchGrid& g, int i, int j) {
  const size_t at = static_cast<size_t>(i) * (g.nv + 1) + j;
  const Vec3& nn = g.normal[at];
  const float n[3] = {float(nn.x), float(nn.y), float(nn.z)};
  if (normal_) normal_(n);
  // Surface vertices are affine, rational or not (GLU's rule, and Mesa's too).
  const Vec4& h = g.h[at];
  const double iw = 1.0 / h.w;
  const float p[3] = {float(h.x * iw), float(h.y * iw), float(h.z * iw)};
  if (vertex_) vertex_(p, 3);
}

void NurbsRenderer::emit_vertex(double u, double v) {
  const SurfacePoint sp = surface_.evaluate(u, v);
  const float n[3] = {float(sp.normal.x), float(sp.normal.y), float(sp.normal.z)};
  if (normal_) normal_(n);
  const float p[3] = {float(sp.position.x), float(sp.position.y), float(sp.position.z)};
  if (vertex_) vertex_(p, 3);
}

void NurbsRenderer::end_surface() {
  require(State::Surface, "end_surface");
  state_ = State::Idle;
  if (!have_surface_) return;
  emit_surface();
  loops_.clear();
}

void NurbsRenderer::emit_surface() {
  const BezierPatches bp = to_bezier_patches(surface_);
  const int ou = bp.degree_u + 1, ov = bp.degree_v + 1;
  std::vector<int> nus(bp.patches.size()), nvs(bp.patches.size());
  for (size_t k = 0; k < bp.patches.size(); ++k) {
    const BezierPatch& p = bp.patches[k];
    patch_steps(p.net, ou, ov, p.u1 - p.u0, p.v1 - p.v0, rule_, nus[k], nvs[k]);
  }
  if (loops_.empty()) {
    // Untrimmed: each patch its own grid of quad strips, as GLU emits it: patches by u
    // segment, v segments from the top down; strips run along v when the patch has at least
    // as many u steps as v steps, else along u.
    PatchGrid grid;
    for (int r = 0; r < bp.segments_u; ++r)
      for (int sv = bp.segments_v - 1; sv >= 0; --sv) {
        const size_t k = static_cast<size_t>(r) * bp.segments_v + sv;
        const int nu = nus[k], nv = nvs[k];
        grid.evaluate(bp.patches[k], bp.degree_u, bp.degree_v, nu, nv);
        if (nu >= nv) {
          for (int i = 0; i < nu; ++i) {  // strips along v, one per u step
            if (begin_) begin_(Primitive::QuadStrip);
            for (int j = 0; j <= nv; ++j) {
              emit_grid_vertex(grid, i, j);
              emit_grid_vertex(grid, i + 1, j);
            }
            if (end_) end_();
          }
        } else {
          for (int j = nv - 1; j >= 0; --j) {  // strips along u, one per v step, top first
            if (begin_) begin_(Primitive::QuadStrip);
            for (int i = 0; i <= nu; ++i) {
              emit_grid_vertex(grid, i, j + 1);
              emit_grid_vertex(grid, i, j);
            }
            if (end_) end_();
          }
        }
      }
    return;
  }
  // Trimmed: one tensor grid (the finest steps of each patch column and row), then the
  // trimmed region triangulated within its cells.
  std::vector<double> us, vs;
  for (int r = 0; r < bp.segments_u; ++r) {
    int n = 1;
    for (int s = 0; s < bp.segments_v; ++s) n = std::max(n, nus[r * bp.segments_v + s]);
    const BezierPatch& p = bp.patches[r * bp.segments_v];
    for (int i = 0; i < n; ++i) us.push_back(p.u0 + (p.u1 - p.u0) * i / n);
  }
  us.push_back(bp.patches.back().u1);
  for (int s = 0; s < bp.segments_v; ++s) {
    int n = 1;
    for (int r = 0; r < bp.segments_u; ++r) n = std::max(n, nvs[r * bp.segments_v + s]);
    const BezierPatch& p = bp.patches[s];
    for (int i = 0; i < n; ++i) vs.push_back(p.v0 + (p.v1 - p.v0) * i / n);
  }
  vs.push_back(bp.patches.back().v1);
  const std::vector<UvTriangle> tris = triangulate_trimmed(loops_, us, vs);
  if (tris.empty()) return;
  if (begin_) begin_(Primitive::Triangles);
  for (const UvTriangle& t : tris)
    for (const Vec2& p : t) emit_vertex(p.x, p.y);
  if (end_) end_();
}

}  // namespace strale::curves
