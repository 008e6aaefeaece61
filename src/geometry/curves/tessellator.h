// A GLU-style NURBS tessellator: the renderer object of gluNewNurbsRenderer in
// GLU_NURBS_TESSELLATOR mode. Same calls, same argument meaning, same sampling properties and
// the same begin / vertex / normal / end callbacks; float in and out like GLU, double inside.
//
//   NurbsRenderer r;
//   r.set_property(kGluSamplingMethod, kGluDomainDistance);
//   r.set_property(kGluUStep, 10);
//   r.set_vertex_callback([](const float* v, int n) { ... });  // n = 3: x, y, z
//   r.begin_curve();
//   r.nurbs_curve(12, knots, 4, ctl, 3, kMap1Vertex4);
//   r.end_curve();
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "geometry/curves/nurbs_curve.h"
#include "geometry/curves/nurbs_surface.h"
#include "geometry/curves/sampling.h"
#include "geometry/curves/trim_region.h"

namespace strale::curves {

// GL / GLU enumerant values, so code written against GLU reads the same.
enum : unsigned {
  kMap1Vertex3 = 0x0D97,  // GL_MAP1_VERTEX_3
  kMap1Vertex4 = 0x0D98,  // GL_MAP1_VERTEX_4 (homogeneous w*x, w*y, w*z, w)
  kMap2Vertex3 = 0x0DB7,
  kMap2Vertex4 = 0x0DB8,
  kMap1Trim2 = 100210,  // GLU_MAP1_TRIM_2 (u, v)
  kMap1Trim3 = 100211,  // GLU_MAP1_TRIM_3 (w*u, w*v, w)
  kGluSamplingTolerance = 100203,
  kGluParametricTolerance = 100202,
  kGluSamplingMethod = 100205,
  kGluUStep = 100206,
  kGluVStep = 100207,
  kGluAutoLoadMatrix = 100200,
  kGluCulling = 100201,
  kGluDisplayMode = 100204,
  kGluNurbsMode = 100160,
  kGluNurbsTessellator = 100161,
  kGluObjectParametricError = 100208,
  kGluObjectPathLength = 100209,
  kGluPathLength = 100215,
  kGluParametricError = 100216,
  kGluDomainDistance = 100217,
};

// Primitive types as GL numbers them.
enum class Primitive : unsigned {
  LineStrip = 0x0003,
  Triangles = 0x0004,
  TriangleStrip = 0x0005,
  TriangleFan = 0x0006,
  QuadStrip = 0x0008,
};

struct BezierPatch;

// One Bezier patch evaluated on an (nu+1) x (nv+1) grid: homogeneous points and unit normals,
// index i * (nv + 1) + j for the i-th u and j-th v line.
struct PatchGrid {
  int nu = 0, nv = 0;
  std::vector<Vec4> h;
  std::vector<Vec3> normal;
  void evaluate(const BezierPatch& p, int degree_u, int degree_v, int nu, int nv);
};

class NurbsRenderer {
 public:
  using BeginCallback = std::function<void(Primitive)>;
  // Vertices are affine x, y, z (count 3), as GLU specifies; with sampling().mesa_quirks a
  // rational curve's vertices come as Mesa hands them, homogeneous w x, w y, w z, w (count 4).
  using VertexCallback = std::function<void(const float* v, int count)>;
  using NormalCallback = std::function<void(const float* n)>;
  using EndCallback = std::function<void()>;

  // gluNurbsProperty. Unknown properties or values throw CurveError. GLU_AUTO_LOAD_MATRIX must
  // stay GL_FALSE (there is no GL state to read); load matrices explicitly instead.
  void set_property(unsigned property, float value);
  float get_property(unsigned property) const;
  // gluLoadSamplingMatrices: GL column-major model-view and projection, and the viewport.
  void load_sampling_matrices(const float model[16], const float proj[16], const int viewport[4]);
  const SamplingRule& sampling() const { return rule_; }
  SamplingRule& sampling() { return rule_; }

  void set_begin_callback(BeginCallback f) { begin_ = std::move(f); }
  void set_vertex_callback(VertexCallback f) { vertex_ = std::move(f); }
  void set_normal_callback(NormalCallback f) { normal_ = std::move(f); }
  void set_end_callback(EndCallback f) { end_ = std::move(f); }

  void begin_curve();
  // gluNurbsCurve: knot_count = control points + order; stride in floats between points.
  // Inside begin_trim/end_trim the type must be kMap1Trim2 or kMap1Trim3.
  void nurbs_curve(int knot_count, const float* knots, int stride, const float* ctl, int order,
                   unsigned type);
  void end_curve();

  void begin_surface();
  // gluNurbsSurface: s runs along the first parameter; point (i, j) is at
  // ctl[i * s_stride + j * t_stride].
  void nurbs_surface(int s_knot_count, const float* s_knots, int t_knot_count, const float* t_knots,
                     int s_stride, int t_stride, const float* ctl, int s_order, int t_order,
                     unsigned type);
  void begin_trim();
  // gluPwlCurve: a polyline of `count` points, kMap1Trim2 or kMap1Trim3.
  void pwl_curve(int count, const float* data, int stride, unsigned type);
  void end_trim();
  void end_surface();

 private:
  enum class State { Idle, Curve, Surface, Trim };
  SamplingRule rule_;
  State state_ = State::Idle;
  std::vector<std::pair<NurbsCurve, bool>> curves_;  // curve, rational input
  bool have_surface_ = false;
  NurbsSurface surface_;
  std::vector<TrimLoop> loops_;
  TrimLoop current_loop_;
  BeginCallback begin_;
  VertexCallback vertex_;
  NormalCallback normal_;
  EndCallback end_;

  void require(State s, const char* call) const;
  void emit_curve(const NurbsCurve& c, bool homogeneous);
  void emit_surface();
  void emit_vertex(double u, double v);
  void emit_grid_vertex(const PatchGrid& g, int i, int j);
};

}  // namespace strale::curves
