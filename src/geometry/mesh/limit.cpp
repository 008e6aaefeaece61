// Limit masks: Halstead, Kass and DeRose (1993) for smooth Catmull-Clark vertices, Loop's
// eigen-analysis for smooth Loop vertices, the cubic B-spline (a + 4v + b) / 6 along creases,
// and for the tangent across a crease or boundary Biermann, Levin and Zorin (2000)
// (Catmull-Clark) and Hoppe et al. (1994) (Loop).
#include "geometry/mesh/limit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/mesh/crease_rules.h"
#include "geometry/mesh/loop_weights.h"

namespace strale::mesh {

namespace {

using detail::Rule;
constexpr double kPi = std::numbers::pi;

// The one-ring of a vertex in counter-clockwise order: edge i goes to ring[i]; face i lies
// between edges i and i+1 and, for a quad, has `diag[i]` opposite the vertex.
struct Ring {
  std::vector<Vec3> edge_end, diag;
  std::vector<float> sharp;
  int faces = 0;
  bool boundary = false;
};

void gather(const Mesh& m, Index v, BoundaryRule br, Ring& r) {
  r.edge_end.clear();
  r.diag.clear();
  r.sharp.clear();
  r.faces = 0;
  r.boundary = false;
  const Index h0 = m.vertex_halfedge(v);
  Index h = h0;
  for (;;) {
    r.edge_end.push_back(m.position(m.dest(h)));
    r.sharp.push_back(detail::effective_edge_sharpness(m, m.edge_of(h)));
    r.diag.push_back(m.position(m.origin(m.next(m.next(h)))));
    ++r.faces;
    const Index p = m.prev(h);
    const Index t = m.twin(p);
    if (t == kNone) {
      r.boundary = true;
      r.edge_end.push_back(m.position(m.origin(p)));
      r.sharp.push_back(kInfiniteSharpness);
      break;
    }
    h = t;
    if (h == h0) break;
  }
}

Vec3 ring_area_normal(const Vec3& v, const Ring& r) {
  Vec3 n;
  for (int i = 0; i < r.faces; ++i) {
    const Vec3& a = r.edge_end[i];
    const Vec3& b = r.edge_end[(i + 1) % r.edge_end.size()];
    n += cross(a - v, b - v);
  }
  return n;
}

// Tangent across a crease into the span of `k` faces that starts at edge `a`.
Vec3 cross_tangent_cc(const Vec3& v, const Ring& r, int a, int k) {
  const int ne = int(r.edge_end.size());
  auto E = [&](int i) { return r.edge_end[(a + i) % ne]; };
  auto F = [&](int i) { return r.diag[(a + i) % r.faces]; };
  if (k == 1) return (E(0) + E(1)) * 3.0 - v * 6.0;
  if (k == 2) return (v * -4.0 - E(0) + E(1) * 4.0 - E(2) + F(0) + F(1)) / 6.0;
  const double th = kPi / k, c = std::cos(th), s = std::sin(th);
  const double rr = (c + 1.0) / s;
  Vec3 t = v * (4.0 * rr * (c - 1.0)) + (E(0) + E(k)) * (-rr * (1.0 + 2.0 * c));
  for (int i = 0; i < k; ++i) {
    const double si = std::sin(i * th), sn = std::sin((i + 1) * th);
    if (i > 0) t += E(i) * (4.0 * si);
    t += F(i) * (si + sn);
  }
  return t;
}

Vec3 cross_tangent_loop(const Vec3& v, const Ring& r, int a, int k) {
  const int ne = int(r.edge_end.size());
  auto E = [&](int i) { return r.edge_end[(a + i) % ne]; };
  if (k == 1) return (E(0) + E(1)) * 3.0 - v * 6.0;
  if (k == 2) return E(1) - v;
  if (k == 3) return E(1) + E(2) - v - (E(0) + E(3)) * 0.5;
  const double th = kPi / k;
  Vec3 t = (E(0) + E(k)) * std::sin(th);
  for (int i = 1; i < k; ++i) t += E(i) * ((2.0 * std::cos(th) - 2.0) * std::sin(i * th));
  return -t;
}

// Writes the limit position, the (unnormalised) normal and a first tangent: toward the
// vertex's first edge inside, along a crease toward its first sharp edge.
void limit_vertex(const Mesh& m, Index v, const SubdivisionOptions& o, Ring& r, Vec3& pos,
                  Vec3& nrm, Vec3& tan) {
  const Vec3& pv = m.position(v);
  if (m.vertex_halfedge(v) == kNone) {
    pos = pv;
    nrm = tan = Vec3();
    return;
  }
  gather(m, v, o.boundary, r);
  const int ne = int(r.edge_end.size());
  int sharp = 0, first = -1, second = -1;
  for (int i = 0; i < ne; ++i)
    if (r.sharp[i] > 0.0f) {
      if (sharp == 0) first = i;
      if (sharp == 1) second = i;
      ++sharp;
    }
  Rule rule = detail::rule_for(detail::effective_vertex_sharpness(m, v, o.boundary), sharp);
  const bool cc = o.scheme == Scheme::CatmullClark;
  if (rule == Rule::Smooth && r.faces == 2) rule = Rule::Corner;

  if (rule == Rule::Corner) {
    pos = pv;
    nrm = ring_area_normal(pv, r);
    tan = r.edge_end[0] - pv;
    return;
  }
  if (rule == Rule::Crease) {
    const Vec3& a = r.edge_end[first];
    const Vec3& b = r.edge_end[second];
    pos = (a + pv * 4.0 + b) / 6.0;
    const Vec3 along = a - b;
    const int k = second - first;  // faces of the span from the first sharp edge
    const Vec3 across =
        cc ? cross_tangent_cc(pv, r, first, k) : cross_tangent_loop(pv, r, first, k);
    nrm = cross(along, across);
    tan = along;
    return;
  }
  const int n = r.faces;
  const double dn = n;
  Vec3 t1, t2;
  if (cc) {
    Vec3 se, sf;
    for (int i = 0; i < n; ++i) {
      se += r.edge_end[i];
      sf += r.diag[i];
    }
    pos = (pv * (dn * dn) + se * 4.0 + sf) / (dn * (dn + 5.0));
    // Halstead et al.: edge weights A_n cos(theta_i), face weights cos + cos of next.
    const double th = 2.0 * kPi / n;
    const double an = 1.0 + std::cos(th) + std::cos(th / 2) * std::sqrt(2.0 * (9.0 + std::cos(th)));
    for (int i = 0; i < n; ++i) {
      const double ci = std::cos(i * th), cn = std::cos((i + 1) * th);
      const double si = std::sin(i * th), sn = std::sin((i + 1) * th);
      t1 += r.edge_end[i] * (an * ci) + r.diag[i] * (ci + cn);
      t2 += r.edge_end[i] * (an * si) + r.diag[i] * (si + sn);
    }
  } else {
    Vec3 se;
    for (int i = 0; i < n; ++i) se += r.edge_end[i];
    const double beta = loop_beta(n);
    const double w = 1.0 / (dn + 3.0 / (8.0 * beta));
    pos = pv * (1.0 - dn * w) + se * w;
    const double th = 2.0 * kPi / n;
    for (int i = 0; i < n; ++i) {
      t1 += r.edge_end[i] * std::cos(i * th);
      t2 += r.edge_end[i] * std::sin(i * th);
    }
  }
  nrm = cross(t1, t2);
  tan = t1;
}

}  // namespace

LimitSurface limit_surface(const Mesh& mesh, const SubdivisionOptions& options) {
  if (options.scheme == Scheme::CatmullClark && !mesh.all_quads() && mesh.num_faces() > 0) {
    // The masks need quads around every vertex: take one step; its vertex points keep the
    // parent's indices and have the same limit.
    Mesh child = subdivide_once(mesh, options);
    LimitSurface s = limit_surface(child, options);
    s.positions.resize(mesh.num_vertices());
    s.normals.resize(mesh.num_vertices());
    s.tangents.resize(mesh.num_vertices());
    return s;
  }
  if (options.scheme == Scheme::Loop && !mesh.all_triangles() && mesh.num_faces() > 0)
    throw MeshError("Loop limit needs a triangle mesh (triangulate first)");
  LimitSurface s;
  const Index nv = Index(mesh.num_vertices());
  s.positions.resize(nv);
  s.normals.resize(nv);
  s.tangents.resize(nv);
  Ring ring;
  for (Index v = 0; v < nv; ++v) {
    limit_vertex(mesh, v, options, ring, s.positions[v], s.normals[v], s.tangents[v]);
    const Vec3 n = math::normalize(s.normals[v]);
    s.normals[v] = n;
    // Unit and exactly in the tangent plane (a corner's edge need not be).
    s.tangents[v] = math::normalize(s.tangents[v] - n * dot(s.tangents[v], n));
  }
  return s;
}

void move_to_limit(Mesh& mesh, const SubdivisionOptions& options) {
  mesh.positions() = limit_surface(mesh, options).positions;
}

TriangleList triangle_list(const Mesh& mesh, const std::vector<Vec3>& normals) {
  TriangleList t;
  t.positions = mesh.positions();
  t.normals = normals;
  t.triangles.reserve(mesh.num_halfedges() - 2 * mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    auto fv = mesh.face_vertices(f);
    for (std::size_t i = 1; i + 1 < fv.size(); ++i)
      t.triangles.push_back({fv[0], fv[i], fv[i + 1]});
  }
  return t;
}

TriangleList subdivision_surface(const Mesh& control, const SubdivisionOptions& options, int levels,
                                 bool to_limit) {
  Mesh m = subdivide(control, options, levels);
  LimitSurface s = limit_surface(m, options);
  if (to_limit) m.positions() = s.positions;
  return triangle_list(m, s.normals);
}

int levels_for_edge_length(const Mesh& control, double max_edge_length, int max_levels) {
  double longest = 0;
  for (Index e = 0; e < control.num_edges(); ++e)
    longest = std::max(longest, length(control.position(control.edge_vertex(e, 1)) -
                                       control.position(control.edge_vertex(e, 0))));
  if (!(max_edge_length > 0) || longest <= max_edge_length) return 0;
  const int levels = int(std::ceil(std::log2(longest / max_edge_length)));
  return std::clamp(levels, 0, max_levels);
}

}  // namespace strale::mesh
