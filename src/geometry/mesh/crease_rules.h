// Shared crease bookkeeping for the refinement and limit code (internal header).
#pragma once

#include "geometry/mesh/mesh.h"
#include "geometry/mesh/subdivide.h"

namespace strale::mesh::detail {

enum class Rule { Smooth, Crease, Corner };  // a dart uses the smooth rule

// Uniform creasing: one unit less per step; infinite stays infinite.
inline float decay(float s) {
  if (s >= kInfiniteSharpness) return s;
  return s > 1.0f ? s - 1.0f : 0.0f;
}

inline Rule rule_for(float vertex_sharpness, int sharp_edges) {
  if (vertex_sharpness > 0.0f || sharp_edges > 2) return Rule::Corner;
  return sharp_edges == 2 ? Rule::Crease : Rule::Smooth;
}

// Sharpness as the rules see it: boundary edges are infinitely sharp.
inline float effective_edge_sharpness(const Mesh& m, Index e) {
  return m.is_boundary_edge(e) ? kInfiniteSharpness : m.edge_sharpness(e);
}

// A boundary vertex with one face is a corner under BoundaryRule::EdgeAndCorner.
inline bool is_boundary_corner(const Mesh& m, Index v, BoundaryRule rule) {
  if (rule != BoundaryRule::EdgeAndCorner || !m.is_boundary_vertex(v)) return false;
  Index h = m.vertex_halfedge(v);
  return m.twin(m.prev(h)) == kNone;
}

inline float effective_vertex_sharpness(const Mesh& m, Index v, BoundaryRule rule) {
  return is_boundary_corner(m, v, rule) ? kInfiniteSharpness : m.vertex_sharpness(v);
}

// What a walk around a vertex learns about its sharp edges, in parent and child.
struct SharpInfo {
  int parent_count = 0, child_count = 0;
  Vec3 parent_end[2], child_end[2];  // far ends of the first two sharp edges
  float transition_sum = 0.0f;       // sharpness of what turns smooth in this step
  int transitions = 0;

  void add(float s, const Vec3& far_end) {
    if (s <= 0.0f) return;
    if (parent_count < 2) parent_end[parent_count] = far_end;
    ++parent_count;
    float c = decay(s);
    if (c > 0.0f) {
      if (child_count < 2) child_end[child_count] = far_end;
      ++child_count;
    } else {
      transition_sum += s;
      ++transitions;
    }
  }
};

// Combines the rule masks of a vertex point: `smooth` is the smooth-rule position.
inline Vec3 blend_vertex_point(const Vec3& v, const Vec3& smooth, float vs, const SharpInfo& si) {
  const Rule pr = rule_for(vs, si.parent_count);
  const float cvs = decay(vs);
  const Rule cr = rule_for(cvs, si.child_count);
  auto apply = [&](Rule r, const Vec3* ends) -> Vec3 {
    switch (r) {
      case Rule::Smooth:
        return smooth;
      case Rule::Crease:
        return v * 0.75 + (ends[0] + ends[1]) * 0.125;
      default:
        return v;
    }
  };
  if (pr == cr) return apply(pr, si.parent_count == 2 ? si.parent_end : si.child_end);
  float sum = si.transition_sum;
  int count = si.transitions;
  if (vs > 0.0f && cvs <= 0.0f) {
    sum += vs;
    ++count;
  }
  float w = count ? sum / float(count) : 0.0f;
  if (w > 1.0f) w = 1.0f;
  const double pw = w;
  return apply(pr, si.parent_end) * pw + apply(cr, si.child_end) * (1.0 - pw);
}

// Half-edge navigation specialised for meshes of one face size (faster index arithmetic).
struct QuadNav {
  static Index next(Index h) { return (h & ~3u) | ((h + 1) & 3u); }
  static Index prev(Index h) { return (h & ~3u) | ((h + 3) & 3u); }
  static Index face(Index h) { return h >> 2; }
};
struct TriNav {
  static Index next(Index h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static Index prev(Index h) { return h % 3 == 0 ? h + 2 : h - 1; }
  static Index face(Index h) { return h / 3; }
};
struct AnyNav {
  const Mesh* m;
  Index next(Index h) const { return m->next(h); }
  Index prev(Index h) const { return m->prev(h); }
  Index face(Index h) const { return m->face_of(h); }
};

}  // namespace strale::mesh::detail
