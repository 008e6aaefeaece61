// A manifold polygon mesh with full adjacency, stored as flat half-edge arrays.
//
// Half-edge h is the h-th face corner: faces own the contiguous range
// [face_begin(f), face_begin(f+1)), the half-edge of a corner leaves that corner's vertex
// towards the next corner. twin(h) is the opposite half-edge, kNone on a boundary.
// Everything is an index into a flat vector: no per-element allocation.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/vec.h"

namespace strale::mesh {

using math::Vec3;
using Index = std::uint32_t;
inline constexpr Index kNone = 0xffffffffu;

// Sharpness at or above this is infinitely sharp (the value OpenSubdiv uses too).
inline constexpr float kInfiniteSharpness = 10.0f;

// A mesh that cannot be represented, with the face it was found at (kNone if none).
class MeshError : public std::runtime_error {
 public:
  MeshError(const std::string& what, Index face = kNone) : std::runtime_error(what), face_(face) {}
  Index face() const { return face_; }

 private:
  Index face_;
};

struct MeshStats {
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
  long euler = 0;  // V - E + F
};

class Mesh {
 public:
  Mesh() = default;

  // Builds the adjacency of faces given as sizes and concatenated vertex indices. Throws
  // MeshError for faces with fewer than 3 vertices, indices out of range, a vertex used twice
  // by one face, an edge used by more than two faces or twice in one direction (inconsistent
  // orientation), and vertices whose faces do not form one fan (non-manifold vertex).
  static Mesh from_faces(std::vector<Vec3> positions, std::span<const Index> face_sizes,
                         std::span<const Index> face_vertices);
  static Mesh from_faces(std::vector<Vec3> positions, const std::vector<std::vector<Index>>& faces);

  std::size_t num_vertices() const { return pos_.size(); }
  std::size_t num_faces() const {
    if (n_) return he_vert_.size() / n_;
    return face_begin_.empty() ? 0 : face_begin_.size() - 1;
  }
  std::size_t num_edges() const { return edge_he_.size(); }
  std::size_t num_halfedges() const { return he_vert_.size(); }

  const std::vector<Vec3>& positions() const { return pos_; }
  std::vector<Vec3>& positions() { return pos_; }
  const Vec3& position(Index v) const { return pos_[v]; }

  Index face_begin(Index f) const { return n_ ? f * n_ : face_begin_[f]; }
  Index face_size(Index f) const { return n_ ? n_ : face_begin_[f + 1] - face_begin_[f]; }
  std::span<const Index> face_vertices(Index f) const {
    return {he_vert_.data() + face_begin(f), face_size(f)};
  }
  // All faces' vertices concatenated (face f's start at face_begin(f)).
  const std::vector<Index>& corner_vertices() const { return he_vert_; }

  Index origin(Index h) const { return he_vert_[h]; }
  Index dest(Index h) const { return he_vert_[next(h)]; }
  Index face_of(Index h) const { return n_ ? h / n_ : he_face_[h]; }
  Index twin(Index h) const { return he_twin_[h]; }
  Index edge_of(Index h) const { return he_edge_[h]; }
  Index next(Index h) const {
    if (n_) return (h + 1) % n_ == 0 ? h + 1 - n_ : h + 1;
    Index f = he_face_[h];
    return h + 1 == face_begin_[f + 1] ? face_begin_[f] : h + 1;
  }
  Index prev(Index h) const {
    if (n_) return h % n_ == 0 ? h + n_ - 1 : h - 1;
    Index f = he_face_[h];
    return h == face_begin_[f] ? face_begin_[f + 1] - 1 : h - 1;
  }
  // One half-edge of the edge; its twin (if any) is the other.
  Index edge_halfedge(Index e) const { return edge_he_[e]; }
  Index edge_vertex(Index e, int i) const {
    return i == 0 ? origin(edge_he_[e]) : dest(edge_he_[e]);
  }
  bool is_boundary_edge(Index e) const { return he_twin_[edge_he_[e]] == kNone; }
  // An outgoing half-edge; on a boundary vertex the one without twin, so that turning
  // counter-clockwise with twin(prev(h)) visits every face. kNone for an unused vertex.
  Index vertex_halfedge(Index v) const { return vert_he_[v]; }
  bool is_boundary_vertex(Index v) const {
    return vert_he_[v] != kNone && he_twin_[vert_he_[v]] == kNone;
  }
  // Number of edges at v.
  int valence(Index v) const;
  // The edge joining a and b, or kNone.
  Index find_edge(Index a, Index b) const;

  bool all_quads() const { return n_ == 4; }
  bool all_triangles() const { return n_ == 3; }

  // Crease sharpness: 0 smooth, >= kInfiniteSharpness infinitely sharp, between: semi-sharp.
  float edge_sharpness(Index e) const { return edge_sharp_.empty() ? 0.0f : edge_sharp_[e]; }
  float vertex_sharpness(Index v) const { return vert_sharp_.empty() ? 0.0f : vert_sharp_[v]; }
  void set_edge_sharpness(Index e, float s);
  void set_vertex_sharpness(Index v, float s);
  // Sharpness of the edge joining a and b; false (and nothing set) if there is none.
  bool set_crease(Index a, Index b, float s);
  bool has_creases() const { return !edge_sharp_.empty() || !vert_sharp_.empty(); }
  const std::vector<float>& edge_sharpness_array() const { return edge_sharp_; }
  const std::vector<float>& vertex_sharpness_array() const { return vert_sharp_; }

  std::size_t boundary_loops() const;
  MeshStats stats() const;

  // Face normal by Newell's method (robust for non-planar n-gons), not normalized.
  Vec3 face_normal(Index f) const;
  Vec3 face_centroid(Index f) const;

 private:
  friend struct MeshAccess;  // the refinement code fills the arrays directly
  void build_adjacency();
  void finish_uniform_size();

  std::vector<Vec3> pos_;
  // Face starts (num_faces + 1) and the face of each half-edge: empty, and implied by n_,
  // when all faces have n_ vertices, as every subdivided mesh has.
  std::vector<Index> face_begin_, he_face_;
  std::vector<Index> he_vert_, he_twin_, he_edge_;
  std::vector<Index> edge_he_;
  std::vector<Index> vert_he_;
  std::vector<float> edge_sharp_, vert_sharp_;  // empty when all zero
  Index n_ = 0;                                 // size shared by every face, 0 if mixed
};

// Access to the raw arrays for code that builds meshes whose adjacency it already knows.
struct MeshAccess {
  static std::vector<Vec3>& pos(Mesh& m) { return m.pos_; }
  static std::vector<Index>& he_vert(Mesh& m) { return m.he_vert_; }
  static std::vector<Index>& he_twin(Mesh& m) { return m.he_twin_; }
  static std::vector<Index>& he_edge(Mesh& m) { return m.he_edge_; }
  static std::vector<Index>& edge_he(Mesh& m) { return m.edge_he_; }
  static std::vector<Index>& vert_he(Mesh& m) { return m.vert_he_; }
  static std::vector<float>& edge_sharp(Mesh& m) { return m.edge_sharp_; }
  static std::vector<float>& vert_sharp(Mesh& m) { return m.vert_sharp_; }
  static const std::vector<Index>& he_twin(const Mesh& m) { return m.he_twin_; }
  static const std::vector<Index>& he_edge(const Mesh& m) { return m.he_edge_; }
  static const std::vector<Index>& edge_he(const Mesh& m) { return m.edge_he_; }
  // Declares every face to have n vertices (face_begin / he_face stay implied).
  static void set_uniform_size(Mesh& m, Index n) {
    m.n_ = n;
    m.face_begin_.clear();
    m.he_face_.clear();
  }
};

}  // namespace strale::mesh
