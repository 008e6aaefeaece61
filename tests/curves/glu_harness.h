// Runs Mesa's GLU NURBS tessellator headless (GLU_NURBS_TESSELLATOR mode, no GL context)
// and Strale's NurbsRenderer with the same settings, collecting what the callbacks hand out.
#pragma once

#include <GL/glu.h>

#include <vector>

#include "geometry/curves/tessellator.h"

namespace strale::curves::testing {

struct Strip {
  unsigned type = 0;
  std::vector<std::vector<float>> vertices;  // 3 or 4 floats each
  std::vector<std::vector<float>> normals;
};
using Output = std::vector<Strip>;

struct Settings {
  unsigned method = GLU_DOMAIN_DISTANCE;
  float u_step = 10, v_step = 10;
  float sampling_tolerance = 50;
  float parametric_tolerance = 0.5f;
  float model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float proj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  int viewport[4] = {0, 0, 200, 200};
};

namespace detail {
inline Output* g_out = nullptr;
inline void GLAPIENTRY on_begin(GLenum t) {
  g_out->push_back({static_cast<unsigned>(t), {}, {}});
}
inline void GLAPIENTRY on_vertex3(GLfloat* v) {
  g_out->back().vertices.push_back({v[0], v[1], v[2]});
}
inline void GLAPIENTRY on_vertex4(GLfloat* v) {
  g_out->back().vertices.push_back({v[0], v[1], v[2], v[3]});
}
inline void GLAPIENTRY on_normal(GLfloat* n) {
  g_out->back().normals.push_back({n[0], n[1], n[2]});
}
inline void GLAPIENTRY on_end() {}
}  // namespace detail

// A GLU renderer in tessellator mode with the settings; `rational` picks the vertex callback
// that reads four floats.
class Glu {
 public:
  Glu(const Settings& s, bool rational, Output& out) : nurb_(gluNewNurbsRenderer()) {
    detail::g_out = &out;
    gluNurbsProperty(nurb_, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsCallback(nurb_, GLU_NURBS_BEGIN, (void(GLAPIENTRY*)())detail::on_begin);
    gluNurbsCallback(nurb_, GLU_NURBS_VERTEX,
                     rational ? (void(GLAPIENTRY*)())detail::on_vertex4
                              : (void(GLAPIENTRY*)())detail::on_vertex3);
    gluNurbsCallback(nurb_, GLU_NURBS_NORMAL, (void(GLAPIENTRY*)())detail::on_normal);
    gluNurbsCallback(nurb_, GLU_NURBS_END, (void(GLAPIENTRY*)())detail::on_end);
    gluNurbsProperty(nurb_, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
    gluLoadSamplingMatrices(nurb_, s.model, s.proj, s.viewport);
    gluNurbsProperty(nurb_, GLU_SAMPLING_METHOD, static_cast<float>(s.method));
    gluNurbsProperty(nurb_, GLU_U_STEP, s.u_step);
    gluNurbsProperty(nurb_, GLU_V_STEP, s.v_step);
    gluNurbsProperty(nurb_, GLU_SAMPLING_TOLERANCE, s.sampling_tolerance);
    gluNurbsProperty(nurb_, GLU_PARAMETRIC_TOLERANCE, s.parametric_tolerance);
  }
  ~Glu() { gluDeleteNurbsRenderer(nurb_); }
  GLUnurbs* get() { return nurb_; }

 private:
  GLUnurbs* nurb_;
};

inline void configure(NurbsRenderer& r, const Settings& s, Output& out) {
  r.set_property(kGluSamplingMethod, static_cast<float>(s.method));
  r.set_property(kGluUStep, s.u_step);
  r.set_property(kGluVStep, s.v_step);
  r.set_property(kGluSamplingTolerance, s.sampling_tolerance);
  r.set_property(kGluParametricTolerance, s.parametric_tolerance);
  r.load_sampling_matrices(s.model, s.proj, s.viewport);
  r.set_begin_callback([&out](Primitive p) { out.push_back({static_cast<unsigned>(p), {}, {}}); });
  r.set_vertex_callback(
      [&out](const float* v, int n) { out.back().vertices.emplace_back(v, v + n); });
  r.set_normal_callback([&out](const float* n) { out.back().normals.emplace_back(n, n + 3); });
}

struct CurveInput {
  std::vector<float> knots, ctl;
  int stride = 3, order = 4;
  bool rational = false;
};

inline Output glu_curve(const CurveInput& c, const Settings& s) {
  Output out;
  Glu glu(s, c.rational, out);
  gluBeginCurve(glu.get());
  gluNurbsCurve(glu.get(), static_cast<GLint>(c.knots.size()), const_cast<float*>(c.knots.data()),
                c.stride, const_cast<float*>(c.ctl.data()), c.order,
                c.rational ? GL_MAP1_VERTEX_4 : GL_MAP1_VERTEX_3);
  gluEndCurve(glu.get());
  return out;
}

inline Output strale_curve(const CurveInput& c, const Settings& s, bool mesa_quirks = false) {
  Output out;
  NurbsRenderer r;
  configure(r, s, out);
  r.sampling().mesa_quirks = mesa_quirks;
  r.begin_curve();
  r.nurbs_curve(static_cast<int>(c.knots.size()), c.knots.data(), c.stride, c.ctl.data(), c.order,
                c.rational ? kMap1Vertex4 : kMap1Vertex3);
  r.end_curve();
  return out;
}

struct SurfaceInput {
  std::vector<float> s_knots, t_knots, ctl;
  int s_stride = 0, t_stride = 3, s_order = 4, t_order = 4;
  bool rational = false;
  std::vector<std::vector<float>> trims;  // closed pwl loops, (u, v) pairs
  // Closed NURBS trimming curves, GLU_MAP1_TRIM_3 (w u, w v, w per point).
  struct NurbsTrim {
    std::vector<float> knots, ctl;
    int order = 3;
  };
  std::vector<NurbsTrim> nurbs_trims;
};

inline Output glu_surface(const SurfaceInput& in, const Settings& s) {
  Output out;
  Glu glu(s, false, out);  // surface vertices are affine even for rational surfaces
  gluBeginSurface(glu.get());
  gluNurbsSurface(glu.get(), static_cast<GLint>(in.s_knots.size()),
                  const_cast<float*>(in.s_knots.data()), static_cast<GLint>(in.t_knots.size()),
                  const_cast<float*>(in.t_knots.data()), in.s_stride, in.t_stride,
                  const_cast<float*>(in.ctl.data()), in.s_order, in.t_order,
                  in.rational ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
  for (const auto& loop : in.trims) {
    gluBeginTrim(glu.get());
    gluPwlCurve(glu.get(), static_cast<GLint>(loop.size() / 2), const_cast<float*>(loop.data()), 2,
                GLU_MAP1_TRIM_2);
    gluEndTrim(glu.get());
  }
  for (const auto& t : in.nurbs_trims) {
    gluBeginTrim(glu.get());
    gluNurbsCurve(glu.get(), static_cast<GLint>(t.knots.size()), const_cast<float*>(t.knots.data()),
                  3, const_cast<float*>(t.ctl.data()), t.order, GLU_MAP1_TRIM_3);
    gluEndTrim(glu.get());
  }
  gluEndSurface(glu.get());
  return out;
}

inline Output strale_surface(const SurfaceInput& in, const Settings& s) {
  Output out;
  NurbsRenderer r;
  configure(r, s, out);
  r.begin_surface();
  r.nurbs_surface(static_cast<int>(in.s_knots.size()), in.s_knots.data(),
                  static_cast<int>(in.t_knots.size()), in.t_knots.data(), in.s_stride, in.t_stride,
                  in.ctl.data(), in.s_order, in.t_order, in.rational ? kMap2Vertex4 : kMap2Vertex3);
  for (const auto& loop : in.trims) {
    r.begin_trim();
    r.pwl_curve(static_cast<int>(loop.size() / 2), loop.data(), 2, kMap1Trim2);
    r.end_trim();
  }
  for (const auto& t : in.nurbs_trims) {
    r.begin_trim();
    r.nurbs_curve(static_cast<int>(t.knots.size()), t.knots.data(), 3, t.ctl.data(), t.order,
                  kMap1Trim3);
    r.end_trim();
  }
  r.end_surface();
  return out;
}

}  // namespace strale::curves::testing
