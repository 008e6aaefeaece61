// Curve and surface evaluation speed, and tessellation against Mesa's GLU at equal settings
// (equal settings give identical vertex counts; tests/curves/glu_oracle_test.cpp checks that).
// bench/curves.sh runs this and prints the Strale / GLU ratios.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/curves/knots.h"
#include "geometry/curves/nurbs_curve.h"
#include "geometry/curves/nurbs_surface.h"
#include "geometry/curves/tessellator.h"
#include "glu_harness.h"

namespace sc = strale::curves;
using strale::math::Vec3;

namespace {

// A cubic NURBS with 64 control points and uneven weights.
sc::NurbsCurve cubic_curve() {
  std::vector<Vec3> p;
  std::vector<double> w;
  for (int i = 0; i < 64; ++i) {
    p.push_back({double(i), std::sin(i * 0.7) * 3, std::cos(i * 0.3)});
    w.push_back(1 + 0.5 * std::sin(i * 1.3));
  }
  return sc::NurbsCurve::make(3, sc::clamped_knots(64, 3), p, w);
}

// A bicubic NURBS surface on a 16 x 16 net.
sc::NurbsSurface bicubic_surface() {
  std::vector<Vec3> p;
  std::vector<double> w;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      p.push_back({double(i), double(j), std::sin(i * 0.5) * std::cos(j * 0.4) * 2});
      w.push_back(1 + 0.3 * std::sin(i + 2.0 * j));
    }
  return sc::NurbsSurface::make(3, 3, sc::clamped_knots(16, 3), sc::clamped_knots(16, 3), 16, 16, p,
                                w);
}

void BM_CurvePoint(benchmark::State& state) {
  const auto c = cubic_curve();
  const auto [a, b] = c.domain();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(a, b);
  std::vector<double> us(4096);
  for (double& u : us) u = d(rng);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.point(us[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurvePoint);

void BM_CurveSamplerUniform(benchmark::State& state) {
  const auto c = cubic_curve();
  const sc::CurveSampler s(c);
  std::vector<Vec3> out(state.range(0));
  for (auto _ : state) {
    s.sample_uniform(int(out.size()), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CurveSamplerUniform)->Arg(10000);

void BM_CurveSamplerRandom(benchmark::State& state) {
  const auto c = cubic_curve();
  const sc::CurveSampler s(c);
  const auto [a, b] = c.domain();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(a, b);
  std::vector<double> us(4096);
  for (double& u : us) u = d(rng);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.point(us[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurveSamplerRandom);

void BM_SurfacePoint(benchmark::State& state) {
  const auto s = bicubic_surface();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(0, 13);
  std::vector<std::pair<double, double>> uv(4096);
  for (auto& p : uv) p = {d(rng), d(rng)};
  size_t i = 0;
  for (auto _ : state) {
    const auto& p = uv[i++ & 4095];
    benchmark::DoNotOptimize(s.point(p.first, p.second));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfacePoint);

void BM_SurfacePointNormal(benchmark::State& state) {
  const auto s = bicubic_surface();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(0, 13);
  std::vector<std::pair<double, double>> uv(4096);
  for (auto& p : uv) p = {d(rng), d(rng)};
  size_t i = 0;
  for (auto _ : state) {
    const auto& p = uv[i++ & 4095];
    benchmark::DoNotOptimize(s.evaluate(p.first, p.second));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfacePointNormal);

// ---- tessellation, Strale and GLU with the same input and settings ----

namespace st = strale::curves::testing;

st::CurveInput curve_input() {
  const auto c = cubic_curve();
  st::CurveInput in;
  in.knots.assign(c.knots.begin(), c.knots.end());
  for (const auto& h : c.points)
    in.ctl.insert(in.ctl.end(), {float(h.x), float(h.y), float(h.z), float(h.w)});
  in.stride = 4;
  in.order = 4;
  in.rational = true;
  return in;
}

st::SurfaceInput surface_input() {
  const auto s = bicubic_surface();
  st::SurfaceInput in;
  in.s_knots.assign(s.knots_u.begin(), s.knots_u.end());
  in.t_knots.assign(s.knots_v.begin(), s.knots_v.end());
  for (const auto& h : s.points)
    in.ctl.insert(in.ctl.end(), {float(h.x), float(h.y), float(h.z), float(h.w)});
  in.t_stride = 4;
  in.s_stride = 4 * 16;
  in.rational = true;
  return in;
}

st::Settings curve_settings(int method) {
  st::Settings s;
  if (method == 0) {
    s.method = GLU_DOMAIN_DISTANCE;
    s.u_step = 64;
  } else {
    s.method = GLU_PATH_LENGTH;
    s.u_step = 1000;
    s.sampling_tolerance = 0.5f;  // 200 x 200 viewport
  }
  return s;
}

// Callbacks that only count and touch the data, so the comparison measures the tessellators
// and not the collection of their output.
size_t g_count = 0;
float g_sum = 0;
void GLAPIENTRY count_vertex(GLfloat* v) {
  ++g_count, g_sum += v[0];
}
void GLAPIENTRY count_normal(GLfloat* n) {
  g_sum += n[0];
}
void GLAPIENTRY ignore_begin(GLenum) {}
void GLAPIENTRY ignore_end() {}

GLUnurbs* glu_renderer(const st::Settings& s) {
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsCallback(n, GLU_NURBS_BEGIN, (void(GLAPIENTRY*)())ignore_begin);
  gluNurbsCallback(n, GLU_NURBS_VERTEX, (void(GLAPIENTRY*)())count_vertex);
  gluNurbsCallback(n, GLU_NURBS_NORMAL, (void(GLAPIENTRY*)())count_normal);
  gluNurbsCallback(n, GLU_NURBS_END, (void(GLAPIENTRY*)())ignore_end);
  gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
  gluLoadSamplingMatrices(n, s.model, s.proj, s.viewport);
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, float(s.method));
  gluNurbsProperty(n, GLU_U_STEP, s.u_step);
  gluNurbsProperty(n, GLU_V_STEP, s.v_step);
  gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, s.sampling_tolerance);
  return n;
}

void strale_renderer(sc::NurbsRenderer& r, const st::Settings& s) {
  r.set_property(sc::kGluSamplingMethod, float(s.method));
  r.set_property(sc::kGluUStep, s.u_step);
  r.set_property(sc::kGluVStep, s.v_step);
  r.set_property(sc::kGluSamplingTolerance, s.sampling_tolerance);
  r.load_sampling_matrices(s.model, s.proj, s.viewport);
  r.sampling().mesa_quirks = true;  // the very same vertex counts as GLU
  r.set_vertex_callback([](const float* v, int) { ++g_count, g_sum += v[0]; });
  r.set_normal_callback([](const float* n) { g_sum += n[0]; });
}

void BM_TessellateCurve_Strale(benchmark::State& state) {
  const auto in = curve_input();
  const auto set = curve_settings(int(state.range(0)));
  sc::NurbsRenderer r;
  strale_renderer(r, set);
  g_count = 0;
  for (auto _ : state) {
    r.begin_curve();
    r.nurbs_curve(int(in.knots.size()), in.knots.data(), in.stride, in.ctl.data(), in.order,
                  sc::kMap1Vertex4);
    r.end_curve();
  }
  state.SetItemsProcessed(int64_t(g_count));
  state.counters["vertices"] = double(g_count) / double(state.iterations());
}
BENCHMARK(BM_TessellateCurve_Strale)->Arg(0)->Arg(1);

void BM_TessellateCurve_GLU(benchmark::State& state) {
  const auto in = curve_input();
  const auto set = curve_settings(int(state.range(0)));
  GLUnurbs* n = glu_renderer(set);
  g_count = 0;
  for (auto _ : state) {
    gluBeginCurve(n);
    gluNurbsCurve(n, GLint(in.knots.size()), const_cast<float*>(in.knots.data()), in.stride,
                  const_cast<float*>(in.ctl.data()), in.order, GL_MAP1_VERTEX_4);
    gluEndCurve(n);
  }
  gluDeleteNurbsRenderer(n);
  state.SetItemsProcessed(int64_t(g_count));
  state.counters["vertices"] = double(g_count) / double(state.iterations());
}
BENCHMARK(BM_TessellateCurve_GLU)->Arg(0)->Arg(1);

void BM_TessellateSurface_Strale(benchmark::State& state) {
  const auto in = surface_input();
  st::Settings set;
  set.method = GLU_DOMAIN_DISTANCE;
  set.u_step = set.v_step = float(state.range(0));
  sc::NurbsRenderer r;
  strale_renderer(r, set);
  g_count = 0;
  for (auto _ : state) {
    r.begin_surface();
    r.nurbs_surface(int(in.s_knots.size()), in.s_knots.data(), int(in.t_knots.size()),
                    in.t_knots.data(), in.s_stride, in.t_stride, in.ctl.data(), 4, 4,
                    sc::kMap2Vertex4);
    r.end_surface();
  }
  state.SetItemsProcessed(int64_t(g_count));
  state.counters["vertices"] = double(g_count) / double(state.iterations());
}
BENCHMARK(BM_TessellateSurface_Strale)->Arg(8)->Arg(32);

void BM_TessellateSurface_GLU(benchmark::State& state) {
  const auto in = surface_input();
  st::Settings set;
  set.method = GLU_DOMAIN_DISTANCE;
  set.u_step = set.v_step = float(state.range(0));
  GLUnurbs* n = glu_renderer(set);
  g_count = 0;
  for (auto _ : state) {
    gluBeginSurface(n);
    gluNurbsSurface(n, GLint(in.s_knots.size()), const_cast<float*>(in.s_knots.data()),
                    GLint(in.t_knots.size()), const_cast<float*>(in.t_knots.data()), in.s_stride,
                    in.t_stride, const_cast<float*>(in.ctl.data()), 4, 4, GL_MAP2_VERTEX_4);
    gluEndSurface(n);
  }
  gluDeleteNurbsRenderer(n);
  state.SetItemsProcessed(int64_t(g_count));
  state.counters["vertices"] = double(g_count) / double(state.iterations());
}
BENCHMARK(BM_TessellateSurface_GLU)->Arg(8)->Arg(32);

}  // namespace

BENCHMARK_MAIN();
