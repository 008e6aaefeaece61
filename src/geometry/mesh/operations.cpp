#include "geometry/mesh/operations.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

namespace strale::mesh {

namespace {

// Faces as sizes + vertex indices, the input of Mesh::from_faces.
struct FaceList {
  std::vector<Index> sizes, verts;
  void add(std::initializer_list<Index> f) {
    sizes.push_back(Index(f.size()));
    verts.insert(verts.end(), f.begin(), f.end());
  }
  void add(std::span<const Index> f) {
    sizes.push_back(Index(f.size()));
    verts.insert(verts.end(), f.begin(), f.end());
  }
};

void check_selection(const Mesh& m, const Selection& s) {
  if (s.size() != m.num_faces())
    throw MeshError("selection has " + std::to_string(s.size()) + " entries for " +
                    std::to_string(m.num_faces()) + " faces");
}

}  // namespace

void copy_creases(const Mesh& from, Mesh& to, const std::vector<Index>* vertex_map) {
  auto map = [&](Index v) {
    if (!vertex_map) return v < to.num_vertices() ? v : kNone;
    return v < vertex_map->size() ? (*vertex_map)[v] : kNone;
  };
  if (!from.edge_sharpness_array().empty()) {
    for (Index e = 0; e < from.num_edges(); ++e) {
      const float s = from.edge_sharpness(e);
      if (s <= 0.0f) continue;
      const Index a = map(from.edge_vertex(e, 0)), b = map(from.edge_vertex(e, 1));
      if (a == kNone || b == kNone) continue;
      const Index te = to.find_edge(a, b);
      if (te != kNone) to.set_edge_sharpness(te, s);
    }
  }
  if (!from.vertex_sharpness_array().empty())
    for (Index v = 0; v < from.num_vertices(); ++v)
      if (map(v) != kNone) to.set_vertex_sharpness(map(v), from.vertex_sharpness(v));
}

Mesh triangulate(const Mesh& m, TriangulateMode mode, Selection* selection) {
  if (selection) check_selection(m, *selection);
  std::vector<Vec3> pos = m.positions();
  FaceList out;
  Selection sel;
  for (Index f = 0; f < m.num_faces(); ++f) {
    auto fv = m.face_vertices(f);
    const char s = selection ? (*selection)[f] : 0;
    std::size_t before = out.sizes.size();
    if (fv.size() == 3) {
      out.add(fv);
    } else if (mode == TriangulateMode::Fan) {
      for (std::size_t i = 1; i + 1 < fv.size(); ++i) out.add({fv[0], fv[i], fv[i + 1]});
    } else {
      const Index c = Index(pos.size());
      pos.push_back(m.face_centroid(f));
      for (std::size_t i = 0; i < fv.size(); ++i) out.add({fv[i], fv[(i + 1) % fv.size()], c});
    }
    sel.insert(sel.end(), out.sizes.size() - before, s);
  }
  Mesh t = Mesh::from_faces(std::move(pos), out.sizes, out.verts);
  copy_creases(m, t);
  if (selection) *selection = std::move(sel);
  return t;
}

Selection select_all(const Mesh& m) {
  return Selection(m.num_faces(), 1);
}

Selection select_faces(const Mesh& m, const std::vector<Index>& faces) {
  Selection s(m.num_faces(), 0);
  for (Index f : faces) {
    if (f >= m.num_faces())
      throw MeshError("face " + std::to_string(f) + " does not exist (the mesh has " +
                      std::to_string(m.num_faces()) + " faces)");
    s[f] = 1;
  }
  return s;
}

Selection select_by_normal(const Mesh& m, const Vec3& direction, double max_angle_degrees) {
  const Vec3 d = math::normalize(direction);
  const double c = std::cos(max_angle_degrees * std::numbers::pi / 180.0);
  Selection s(m.num_faces(), 0);
  for (Index f = 0; f < m.num_faces(); ++f) {
    const Vec3 n = math::normalize(m.face_normal(f));
    s[f] = dot(n, d) >= c - 1e-12;
  }
  return s;
}

Selection select_by_plane(const Mesh& m, const Vec3& normal, double offset) {
  Selection s(m.num_faces(), 0);
  for (Index f = 0; f < m.num_faces(); ++f) s[f] = dot(normal, m.face_centroid(f)) > offset;
  return s;
}

Mesh extrude(const Mesh& m, const Selection& sel, const ExtrudeOptions& o) {
  check_selection(m, sel);
  std::vector<Vec3> pos = m.positions();
  const Index nf = Index(m.num_faces());
  const bool tris = m.all_triangles();

  // Groups of faces that move together: the whole selection, or each face alone.
  std::vector<Index> group(nf, kNone);
  Index groups = 0;
  for (Index f = 0; f < nf; ++f)
    if (sel[f]) group[f] = o.individual ? groups++ : 0;
  if (!o.individual && std::find(sel.begin(), sel.end(), 1) != sel.end()) groups = 1;
  std::vector<Vec3> normal(groups), centroid(groups);
  std::vector<double> weight(groups, 0.0);
  for (Index f = 0; f < nf; ++f) {
    if (group[f] == kNone) continue;
    const Vec3 n = m.face_normal(f);
    normal[group[f]] += n;
    const double a = length(n);
    centroid[group[f]] += m.face_centroid(f) * a;
    weight[group[f]] += a;
  }
  for (Index g = 0; g < groups; ++g) {
    normal[g] = math::normalize(normal[g]);
    if (weight[g] > 0) centroid[g] = centroid[g] / weight[g];
  }

  // A new vertex for each (vertex, group) a moved face uses; the old one stays for the rest.
  std::unordered_map<std::uint64_t, Index> moved;
  auto moved_vertex = [&](Index v, Index g) {
    const std::uint64_t key = (std::uint64_t(v) << 32) | g;
    auto it = moved.find(key);
    if (it != moved.end()) return it->second;
    Vec3 p = m.position(v);
    p = p + (centroid[g] - p) * o.inset + normal[g] * o.distance;
    const Index nv = Index(pos.size());
    pos.push_back(p);
    moved.emplace(key, nv);
    return nv;
  };

  FaceList out;
  std::vector<Index> fv;
  for (Index f = 0; f < nf; ++f) {
    fv.assign(m.face_vertices(f).begin(), m.face_vertices(f).end());
    if (group[f] != kNone)
      for (Index& v : fv) v = moved_vertex(v, group[f]);
    out.add(std::span<const Index>(fv));
  }
  // Side faces along each border half-edge a->b of a group (other side in another group).
  for (Index h = 0; h < m.num_halfedges(); ++h) {
    const Index g = group[m.face_of(h)];
    if (g == kNone) continue;
    const Index t = m.twin(h);
    if (t != kNone && group[m.face_of(t)] == g) continue;
    const Index a = m.origin(h), b = m.dest(h);
    const Index a2 = moved_vertex(a, g), b2 = moved_vertex(b, g);
    // The neighbour keeps b->a (or, if moved too, its own copies); the side joins a->b to
    // the moved b'->a'.
    if (tris) {
      out.add({a, b, b2});
      out.add({a, b2, a2});
    } else {
      out.add({a, b, b2, a2});
    }
  }
  // Faces of a neighbouring group refer to their own copies, so a border between two groups
  // (individual mode) gets sides from both: each joins its group to the original vertices.
  // Vertices inside the selection are now unused: drop them, keeping the others' order.
  std::vector<Index> remap(pos.size(), kNone);
  for (Index v : out.verts) remap[v] = 0;
  std::vector<Vec3> kept;
  for (Index v = 0; v < pos.size(); ++v)
    if (remap[v] == 0) {
      remap[v] = Index(kept.size());
      kept.push_back(pos[v]);
    }
  for (Index& v : out.verts) v = remap[v];
  Mesh r = Mesh::from_faces(std::move(kept), out.sizes, out.verts);
  remap.resize(m.num_vertices());
  copy_creases(m, r, &remap);
  return r;
}

Mesh flip(const Mesh& m) {
  FaceList out;
  std::vector<Index> fv;
  for (Index f = 0; f < m.num_faces(); ++f) {
    fv.assign(m.face_vertices(f).begin(), m.face_vertices(f).end());
    std::reverse(fv.begin(), fv.end());
    out.add(std::span<const Index>(fv));
  }
  Mesh r = Mesh::from_faces(m.positions(), out.sizes, out.verts);
  copy_creases(m, r);
  return r;
}

Mesh weld(const Mesh& m, double tolerance) {
  const Index nv = Index(m.num_vertices());
  const double cell = tolerance > 0 ? tolerance : 1e-300;
  // Hash grid of cell size `tolerance`: a vertex joins an earlier one in its 27 cells.
  std::unordered_map<std::uint64_t, std::vector<Index>> grid;
  auto key = [&](long long x, long long y, long long z) {
    return (std::uint64_t(x) * 73856093u) ^ (std::uint64_t(y) * 19349663u) ^
           (std::uint64_t(z) * 83492791u);
  };
  std::vector<Index> map(nv), keep;
  std::vector<Vec3> pos;
  for (Index v = 0; v < nv; ++v) {
    const Vec3& p = m.position(v);
    const long long cx = std::llround(std::floor(p.x / cell)),
                    cy = std::llround(std::floor(p.y / cell)),
                    cz = std::llround(std::floor(p.z / cell));
    Index found = kNone;
    for (int dx = -1; dx <= 1 && found == kNone; ++dx)
      for (int dy = -1; dy <= 1 && found == kNone; ++dy)
        for (int dz = -1; dz <= 1 && found == kNone; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (Index u : it->second)
            if (length(pos[u] - p) <= tolerance) {
              found = u;
              break;
            }
        }
    if (found == kNone) {
      found = Index(pos.size());
      pos.push_back(p);
      grid[key(cx, cy, cz)].push_back(found);
    }
    map[v] = found;
  }
  FaceList out;
  std::vector<Index> fv;
  for (Index f = 0; f < m.num_faces(); ++f) {
    fv.clear();
    for (Index v : m.face_vertices(f)) {
      const Index w = map[v];
      if (std::find(fv.begin(), fv.end(), w) == fv.end()) fv.push_back(w);
    }
    if (fv.size() >= 3) out.add(std::span<const Index>(fv));
  }
  Mesh r = Mesh::from_faces(std::move(pos), out.sizes, out.verts);
  copy_creases(m, r, &map);
  return r;
}

std::vector<Vec3> vertex_normals(const Mesh& m) {
  std::vector<Vec3> n(m.num_vertices());
  for (Index f = 0; f < m.num_faces(); ++f) {
    const Vec3 fn = math::normalize(m.face_normal(f));
    auto fv = m.face_vertices(f);
    const std::size_t k = fv.size();
    for (std::size_t i = 0; i < k; ++i) {
      const Vec3& p = m.position(fv[i]);
      const Vec3 a = math::normalize(m.position(fv[(i + 1) % k]) - p);
      const Vec3 b = math::normalize(m.position(fv[(i + k - 1) % k]) - p);
      const double angle = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
      n[fv[i]] += fn * angle;
    }
  }
  for (Vec3& v : n) v = math::normalize(v);
  return n;
}

void crease_selection_border(Mesh& m, const Selection& sel, float sharpness) {
  check_selection(m, sel);
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index h = m.edge_halfedge(e), t = m.twin(h);
    const bool a = sel[m.face_of(h)] != 0;
    const bool b = t != kNone && sel[m.face_of(t)] != 0;
    if (a != b || (a && t == kNone)) m.set_edge_sharpness(e, sharpness);
  }
}

}  // namespace strale::mesh
