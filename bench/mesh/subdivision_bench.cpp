// One uniform subdivision level, Strale against OpenSubdiv in the same run: a 262,144-quad
// torus with Catmull-Clark and a 524,288-triangle torus with Loop. Each iteration starts from
// the plain face list and positions and ends with the refined topology and positions, so
// both libraries build their adjacency and refine. Peak heap memory of one iteration is
// counted by replacing the global allocation functions.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <string>

#include "geometry/mesh/operations.h"
#include "geometry/mesh/primitives.h"
#include "geometry/mesh/subdivide.h"

// --- heap accounting --------------------------------------------------------------------
namespace {
std::atomic<long long> g_current{0}, g_peak{0};
void note_alloc(void* p) {
  if (!p) return;
  const long long now = g_current += (long long)malloc_usable_size(p);
  long long peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}
void note_free(void* p) {
  if (p) g_current -= (long long)malloc_usable_size(p);
}
void* counted_alloc(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  note_alloc(p);
  return p;
}
}  // namespace

void* operator new(std::size_t n) {
  return counted_alloc(n);
}
void* operator new[](std::size_t n) {
  return counted_alloc(n);
}
void operator delete(void* p) noexcept {
  note_free(p), std::free(p);
}
void operator delete[](void* p) noexcept {
  note_free(p), std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  note_free(p), std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  note_free(p), std::free(p);
}

namespace {

using namespace strale;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

struct Input {
  std::vector<mesh::Vec3> positions;
  std::vector<mesh::Index> sizes, verts;
  std::vector<int> isizes, iverts;
};

Input make_input(bool triangles) {
  mesh::Mesh m = mesh::make_torus(512, 512);
  if (triangles) m = mesh::triangulate(m, mesh::TriangulateMode::Fan);
  Input in;
  in.positions = m.positions();
  for (mesh::Index f = 0; f < m.num_faces(); ++f) {
    in.sizes.push_back(m.face_size(f));
    in.isizes.push_back(int(m.face_size(f)));
  }
  in.verts = m.corner_vertices();
  in.iverts.assign(in.verts.begin(), in.verts.end());
  return in;
}

const Input& quads() {
  static const Input in = make_input(false);
  return in;
}
const Input& triangles() {
  static const Input in = make_input(true);
  return in;
}

struct OsdPoint {
  double x, y, z;
  void Clear(void* = nullptr) { x = y = z = 0; }
  void AddWithWeight(const OsdPoint& p, double w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
};

void report_memory(benchmark::State& state, long long before) {
  state.counters["peak_MiB"] = double(g_peak.load() - before) / (1024.0 * 1024.0);
}

void strale_level(benchmark::State& state, const Input& in, mesh::Scheme scheme) {
  const mesh::SubdivisionOptions o{scheme, mesh::BoundaryRule::EdgeAndCorner};
  long long before = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<mesh::Vec3> pos = in.positions;  // the mesh takes its own copy
    // Both sides count their copy of the input positions.
    before = g_current.load() - (long long)malloc_usable_size(pos.data());
    g_peak = g_current.load();
    state.ResumeTiming();
    const mesh::Mesh control = mesh::Mesh::from_faces(std::move(pos), in.sizes, in.verts);
    const mesh::Mesh child = mesh::subdivide_once(control, o);
    benchmark::DoNotOptimize(child.positions().data());
  }
  report_memory(state, before);
  state.counters["faces_out"] = double(4 * in.sizes.size());
}

void osd_level(benchmark::State& state, const Input& in, Sdc::SchemeType type) {
  long long before = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<OsdPoint> pos(in.positions.size());
    for (std::size_t i = 0; i < pos.size(); ++i)
      pos[i] = {in.positions[i].x, in.positions[i].y, in.positions[i].z};
    before = g_current.load() - (long long)malloc_usable_size(pos.data());
    g_peak = g_current.load();
    state.ResumeTiming();
    Far::TopologyDescriptor desc;
    desc.numVertices = int(in.positions.size());
    desc.numFaces = int(in.isizes.size());
    desc.numVertsPerFace = in.isizes.data();
    desc.vertIndicesPerFace = in.iverts.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    Far::TopologyRefiner* r = Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
        desc, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(type, sdc));
    Far::TopologyRefiner::UniformOptions uo(1);
    uo.fullTopologyInLastLevel = true;  // as Strale's result: full adjacency of the child
    r->RefineUniform(uo);
    std::vector<OsdPoint> out(r->GetLevel(1).GetNumVertices());
    OsdPoint* dst = out.data();
    Far::PrimvarRefinerReal<double>(*r).Interpolate(1, pos.data(), dst);
    benchmark::DoNotOptimize(out.data());
    state.PauseTiming();
    delete r;
    state.ResumeTiming();
  }
  report_memory(state, before);
}

void BM_Strale_CatmullClark(benchmark::State& s) {
  strale_level(s, quads(), mesh::Scheme::CatmullClark);
}
void BM_OpenSubdiv_CatmullClark(benchmark::State& s) {
  osd_level(s, quads(), Sdc::SCHEME_CATMARK);
}
void BM_Strale_Loop(benchmark::State& s) {
  strale_level(s, triangles(), mesh::Scheme::Loop);
}
void BM_OpenSubdiv_Loop(benchmark::State& s) {
  osd_level(s, triangles(), Sdc::SCHEME_LOOP);
}

BENCHMARK(BM_Strale_CatmullClark)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_OpenSubdiv_CatmullClark)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Strale_Loop)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_OpenSubdiv_Loop)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Prints the usual table, then Strale / OpenSubdiv ratios of time and peak memory.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      auto it = r.counters.find("peak_MiB");
      results_[r.run_name.function_name] = {r.GetAdjustedRealTime(), r.GetAdjustedCPUTime(),
                                            it == r.counters.end() ? 0.0 : double(it->second)};
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const char* scheme : {"CatmullClark", "Loop"}) {
      auto s = results_.find(std::string("BM_Strale_") + scheme);
      auto o = results_.find(std::string("BM_OpenSubdiv_") + scheme);
      if (s == results_.end() || o == results_.end()) continue;
      std::printf(
          "%-12s Strale/OpenSubdiv: time %.3f (CPU time %.3f), peak memory %.3f "
          "(%.1f MiB vs %.1f MiB)\n",
          scheme, s->second.real / o->second.real, s->second.cpu / o->second.cpu,
          s->second.peak / o->second.peak, s->second.peak, o->second.peak);
    }
  }

 private:
  struct Figures {
    double real, cpu, peak;
  };
  std::map<std::string, Figures> results_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
