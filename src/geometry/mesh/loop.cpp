// One Loop step: each triangle becomes three corner triangles and a middle one, written
// with the child's adjacency derived from the parent's.
#include <cmath>
#include <numbers>
#include <string>

#include "geometry/mesh/crease_rules.h"
#include "geometry/mesh/loop_weights.h"
#include "geometry/mesh/refine.h"

namespace strale::mesh {

double loop_beta(int n) {
  if (n == 6) return 1.0 / 16.0;
  const double c = 0.375 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  return (0.625 - c * c) / n;
}

}  // namespace strale::mesh

namespace strale::mesh::detail {

namespace {

// First child half-edge of the corner triangle of parent corner g.
inline Index corner_base(Index g) {
  return 12 * (g / 3) + 3 * (g % 3);
}

void loop_topology(const Mesh& m, Mesh& c) {
  const Index nv = Index(m.num_vertices()), ne = Index(m.num_edges()), nf = Index(m.num_faces());
  const Index* twin = MeshAccess::he_twin(m).data();
  const Index* hedge = MeshAccess::he_edge(m).data();
  const Index* hvert = m.corner_vertices().data();
  const auto& edge_he = MeshAccess::edge_he(m);
  const TriNav nav;

  auto& cv = MeshAccess::he_vert(c);
  auto& ct = MeshAccess::he_twin(c);
  auto& ce = MeshAccess::he_edge(c);
  const std::size_t nch = 12 * std::size_t(nf);
  cv.resize(nch);
  ct.resize(nch);
  ce.resize(nch);
  for (Index f = 0; f < nf; ++f) {
    const Index b = 12 * f;
    for (Index i = 0; i < 3; ++i) {
      const Index h = 3 * f + i, p = nav.prev(h);
      const Index eh = hedge[h], ep = hedge[p];
      const Index k = b + 3 * i;
      cv[k + 0] = hvert[h];
      cv[k + 1] = nv + eh;
      cv[k + 2] = nv + ep;
      const Index t = twin[h], q = twin[p];
      ct[k + 0] = t == kNone ? kNone : corner_base(nav.next(t)) + 2;
      ct[k + 1] = b + 9 + (i + 2) % 3;
      ct[k + 2] = q == kNone ? kNone : corner_base(q);
      ce[k + 0] = 2 * eh + (edge_he[eh] == h ? 0 : 1);
      ce[k + 1] = 2 * ne + h;
      ce[k + 2] = 2 * ep + (edge_he[ep] == p ? 1 : 0);
      // Middle triangle: e(h_i) -> e(h_i+1).
      cv[b + 9 + i] = nv + eh;
      ct[b + 9 + i] = b + 3 * ((i + 1) % 3) + 1;
      ce[b + 9 + i] = 2 * ne + 3 * f + (i + 1) % 3;
    }
  }

  auto& ceh = MeshAccess::edge_he(c);
  ceh.resize(2 * std::size_t(ne) + 3 * nf);
  for (Index e = 0; e < ne; ++e) {
    const Index h = edge_he[e], t = twin[h];
    ceh[2 * e] = corner_base(h);
    ceh[2 * e + 1] = t == kNone ? corner_base(nav.next(h)) + 2 : corner_base(t);
  }
  for (Index h = 0; h < 3 * nf; ++h) ceh[2 * ne + h] = corner_base(h) + 1;

  auto& cvh = MeshAccess::vert_he(c);
  cvh.resize(std::size_t(nv) + ne);
  for (Index v = 0; v < nv; ++v) {
    const Index h = m.vertex_halfedge(v);
    cvh[v] = h == kNone ? kNone : corner_base(h);
  }
  for (Index e = 0; e < ne; ++e) {
    const Index h = edge_he[e];
    cvh[nv + e] = twin[h] == kNone ? corner_base(nav.next(h)) + 2 : corner_base(h) + 1;
  }
  MeshAccess::set_uniform_size(c, 3);
}

template <bool Creases>
void loop_positions(const Mesh& m, BoundaryRule br, Mesh& c) {
  const Index nv = Index(m.num_vertices()), ne = Index(m.num_edges());
  const Vec3* p = m.positions().data();
  const Index* hvert = m.corner_vertices().data();
  auto& out = MeshAccess::pos(c);
  out.resize(std::size_t(nv) + ne);
  Vec3* vp = out.data();
  Vec3* ep = vp + nv;
  const TriNav nav;
  const LoopWeights weights;

  for (Index e = 0; e < ne; ++e) {
    const Index h = m.edge_halfedge(e), t = m.twin(h);
    const Vec3& a = p[hvert[h]];
    const Vec3& b = p[hvert[nav.next(h)]];
    if (t == kNone) {
      ep[e] = (a + b) * 0.5;
      continue;
    }
    const Vec3 smooth = (a + b) * 0.375 + (p[hvert[nav.prev(h)]] + p[hvert[nav.prev(t)]]) * 0.125;
    if constexpr (Creases) {
      const float s = m.edge_sharpness(e);
      if (s >= 1.0f) {
        ep[e] = (a + b) * 0.5;
      } else if (s > 0.0f) {
        const double w = s;
        ep[e] = (a + b) * (0.5 * w) + smooth * (1.0 - w);
      } else {
        ep[e] = smooth;
      }
    } else {
      ep[e] = smooth;
    }
  }

  for (Index v = 0; v < nv; ++v) {
    const Index h0 = m.vertex_halfedge(v);
    const Vec3& pv = p[v];
    if (h0 == kNone) {
      vp[v] = pv;
      continue;
    }
    Vec3 sum;
    int n = 0, faces = 0;
    bool boundary = false;
    SharpInfo si;
    Vec3 last;
    Index h = h0;
    for (;;) {
      const Vec3& far = p[hvert[nav.next(h)]];
      sum += far;
      ++n;
      ++faces;
      if constexpr (Creases) si.add(effective_edge_sharpness(m, m.edge_of(h)), far);
      const Index pr = nav.prev(h);
      const Index t = m.twin(pr);
      if (t == kNone) {
        boundary = true;
        last = p[hvert[pr]];
        if constexpr (Creases) si.add(kInfiniteSharpness, last);
        break;
      }
      h = t;
      if (h == h0) break;
    }
    auto smooth_point = [&] {
      const double beta = weights.beta(n);
      return pv * (1.0 - n * beta) + sum * beta;
    };
    if constexpr (Creases) {
      const Vec3 smooth = boundary ? pv : smooth_point();
      vp[v] = blend_vertex_point(pv, smooth, effective_vertex_sharpness(m, v, br), si);
    } else if (boundary) {
      const bool corner = br == BoundaryRule::EdgeAndCorner && faces == 1;
      vp[v] = corner ? pv : pv * 0.75 + (p[hvert[nav.next(h0)]] + last) * 0.125;
    } else {
      vp[v] = smooth_point();
    }
  }
}

}  // namespace

Mesh loop_step(const Mesh& m, BoundaryRule br) {
  if (!m.all_triangles()) {
    for (Index f = 0; f < m.num_faces(); ++f)
      if (m.face_size(f) != 3)
        throw MeshError("Loop subdivision needs triangles but face " + std::to_string(f) + " has " +
                            std::to_string(m.face_size(f)) + " vertices (triangulate first)",
                        f);
  }
  Mesh c;
  loop_topology(m, c);
  if (m.has_creases())
    loop_positions<true>(m, br, c);
  else
    loop_positions<false>(m, br, c);
  inherit_sharpness(m, c, 2 * Index(m.num_edges()) + 3 * Index(m.num_faces()));
  return c;
}

}  // namespace strale::mesh::detail
