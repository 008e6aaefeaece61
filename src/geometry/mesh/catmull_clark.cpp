// One Catmull-Clark step. The child's adjacency follows from the parent's, so it is written
// directly instead of being searched for again.
#include "geometry/mesh/crease_rules.h"
#include "geometry/mesh/refine.h"

namespace strale::mesh::detail {

namespace {

// Child half-edges of parent corner h: quad (v, e(h), f, e(prev h)) at 4h..4h+3.
template <class Nav>
void cc_topology(const Mesh& m, const Nav& nav, Mesh& c) {
  const Index nv = Index(m.num_vertices()), ne = Index(m.num_edges()), nf = Index(m.num_faces()),
              nh = Index(m.num_halfedges());
  const Index* twin = MeshAccess::he_twin(m).data();
  const Index* hedge = MeshAccess::he_edge(m).data();
  const Index* hvert = m.corner_vertices().data();
  const auto& edge_he = MeshAccess::edge_he(m);

  auto& cv = MeshAccess::he_vert(c);
  auto& ct = MeshAccess::he_twin(c);
  auto& ce = MeshAccess::he_edge(c);
  cv.resize(4 * std::size_t(nh));
  ct.resize(4 * std::size_t(nh));
  ce.resize(4 * std::size_t(nh));
  const Index eoff = nv, foff = nv + ne;
  for (Index h = 0; h < nh; ++h) {
    const Index p = nav.prev(h), n = nav.next(h);
    const Index eh = hedge[h], ep = hedge[p];
    const Index b = 4 * h;
    cv[b + 0] = hvert[h];
    cv[b + 1] = eoff + eh;
    cv[b + 2] = foff + nav.face(h);
    cv[b + 3] = eoff + ep;
    const Index t = twin[h], q = twin[p];
    ct[b + 0] = t == kNone ? kNone : 4 * nav.next(t) + 3;
    ct[b + 1] = 4 * n + 2;
    ct[b + 2] = 4 * p + 1;
    ct[b + 3] = q == kNone ? kNone : 4 * q + 0;
    // Parent edge e splits into 2e (the half at its first half-edge's origin) and 2e+1.
    ce[b + 0] = 2 * eh + (edge_he[eh] == h ? 0 : 1);
    ce[b + 1] = 2 * ne + h;
    ce[b + 2] = 2 * ne + p;
    ce[b + 3] = 2 * ep + (edge_he[ep] == p ? 1 : 0);
  }

  auto& ceh = MeshAccess::edge_he(c);
  ceh.resize(2 * std::size_t(ne) + nh);
  for (Index e = 0; e < ne; ++e) {
    const Index h = edge_he[e], t = twin[h];
    ceh[2 * e] = 4 * h;
    ceh[2 * e + 1] = t == kNone ? 4 * nav.next(h) + 3 : 4 * t;
  }
  for (Index h = 0; h < nh; ++h) ceh[2 * ne + h] = 4 * h + 1;

  auto& cvh = MeshAccess::vert_he(c);
  cvh.resize(std::size_t(nv) + ne + nf);
  for (Index v = 0; v < nv; ++v) {
    Index h = m.vertex_halfedge(v);
    cvh[v] = h == kNone ? kNone : 4 * h;
  }
  for (Index e = 0; e < ne; ++e) {
    const Index h = edge_he[e];
    cvh[eoff + e] = twin[h] == kNone ? 4 * nav.next(h) + 3 : 4 * h + 1;
  }
  for (Index f = 0; f < nf; ++f) cvh[foff + f] = 4 * m.face_begin(f) + 2;
  MeshAccess::set_uniform_size(c, 4);
}

template <class Nav, bool Creases>
void cc_positions(const Mesh& m, const Nav& nav, BoundaryRule br, Mesh& c) {
  const Index nv = Index(m.num_vertices()), ne = Index(m.num_edges()), nf = Index(m.num_faces());
  const Vec3* p = m.positions().data();
  auto& out = MeshAccess::pos(c);
  out.resize(std::size_t(nv) + ne + nf);
  Vec3* vp = out.data();
  Vec3* ep = vp + nv;
  Vec3* fp = ep + ne;
  const Index* hvert = m.corner_vertices().data();

  for (Index f = 0; f < nf; ++f) {
    const Index b = m.face_begin(f), e = m.face_begin(f + 1);
    Vec3 s;
    for (Index h = b; h < e; ++h) s += p[hvert[h]];
    fp[f] = s / double(e - b);
  }

  for (Index e = 0; e < ne; ++e) {
    const Index h = m.edge_halfedge(e), t = m.twin(h);
    const Vec3& a = p[hvert[h]];
    const Vec3& b = p[hvert[nav.next(h)]];
    if (t == kNone) {
      ep[e] = (a + b) * 0.5;
      continue;
    }
    const Vec3 smooth = (a + b + fp[nav.face(h)] + fp[nav.face(t)]) * 0.25;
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
    Vec3 sum_e, sum_f;
    int n = 0;
    bool boundary = false;
    SharpInfo si;
    Index h = h0;
    Vec3 last;
    for (;;) {
      const Vec3& far = p[hvert[nav.next(h)]];
      sum_e += far;
      sum_f += fp[nav.face(h)];
      ++n;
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
    if constexpr (Creases) {
      const double dn = n;
      const Vec3 smooth = boundary ? pv : (pv * (dn - 2.0) + (sum_e + sum_f) / dn) / dn;
      vp[v] = blend_vertex_point(pv, smooth, effective_vertex_sharpness(m, v, br), si);
    } else if (boundary) {
      const bool corner = br == BoundaryRule::EdgeAndCorner && n == 1;
      vp[v] = corner ? pv : pv * 0.75 + (p[hvert[nav.next(h0)]] + last) * 0.125;
    } else {
      const double dn = n;
      vp[v] = (pv * (dn - 2.0) + (sum_e + sum_f) / dn) / dn;
    }
  }
}

template <class Nav>
Mesh cc_step(const Mesh& m, const Nav& nav, BoundaryRule br) {
  Mesh c;
  cc_topology(m, nav, c);
  if (m.has_creases())
    cc_positions<Nav, true>(m, nav, br, c);
  else
    cc_positions<Nav, false>(m, nav, br, c);
  inherit_sharpness(m, c, 2 * Index(m.num_edges()) + Index(m.num_halfedges()));
  return c;
}

}  // namespace

Mesh catmull_clark_step(const Mesh& m, BoundaryRule br) {
  if (m.all_quads()) return cc_step(m, QuadNav{}, br);
  if (m.all_triangles()) return cc_step(m, TriNav{}, br);
  return cc_step(m, AnyNav{&m}, br);
}

void inherit_sharpness(const Mesh& m, Mesh& c, Index child_edges) {
  const Index nv = Index(m.num_vertices()), ne = Index(m.num_edges());
  auto& es = MeshAccess::edge_sharp(c);
  auto& vs = MeshAccess::vert_sharp(c);
  es.clear();
  vs.clear();
  bool any = false;
  for (Index e = 0; e < ne && !any; ++e) any = decay(m.edge_sharpness(e)) > 0.0f;
  if (any) {
    es.assign(child_edges, 0.0f);
    for (Index e = 0; e < ne; ++e) es[2 * e] = es[2 * e + 1] = decay(m.edge_sharpness(e));
  }
  any = false;
  for (Index v = 0; v < nv && !any; ++v) any = decay(m.vertex_sharpness(v)) > 0.0f;
  if (any) {
    vs.assign(c.num_vertices(), 0.0f);
    for (Index v = 0; v < nv; ++v) vs[v] = decay(m.vertex_sharpness(v));
  }
}

}  // namespace strale::mesh::detail
