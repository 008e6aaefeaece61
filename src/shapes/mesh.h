// A triangle mesh as one object (POV-Ray's mesh and mesh2, NURBS and subdivision surfaces once
// tessellated, mesh files): shared world-space vertex, normal and uv arrays, its own compact BVH
// over the triangles, flat or interpolated normals per triangle, and POV-Ray's inside test (a ray
// from the point along inside_vector crosses the mesh an odd number of times).
//
// Per-triangle textures: each triangle names a part, which its hits carry in Hit::part; the
// renderer's primitive gives each part its material. Part 0 is the mesh's own texture.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "accel/bvh.h"
#include "math/vec.h"
#include "shapes/shape.h"

namespace strale::shapes {

using math::Vec2;

struct MeshTriangle {
  std::array<std::uint32_t, 3> v{};
  std::array<std::int32_t, 3> n{-1, -1, -1};   // into normals; -1: a flat triangle
  std::array<std::int32_t, 3> uv{-1, -1, -1};  // into uvs; -1: none
  std::uint32_t part = 0;
};

struct MeshInput {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<MeshTriangle> triangles;
  std::uint32_t part_count = 1;
  std::optional<Vec3> inside_vector;  // world space; unset: the mesh has no inside
};

class Mesh final : public Shape {
 public:
  // Triangles of zero area are dropped (they can never be hit). Indices must be in range (the
  // creation step checks them and reports the object's location).
  explicit Mesh(MeshInput input);
  ~Mesh() override;

  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return bounds_; }
  // The mesh interpolated the triangle's uv_vectors into the hit; (0, 0) where none were given.
  Vec2 surface_uv(const Vec3&, const Vec3&, const Hit& hit) const override { return hit.uv; }

  std::uint32_t part_count() const { return part_count_; }
  std::size_t triangle_count() const { return tris_.size(); }

  // Nearest hit with its triangle (in the input's order, after degenerate ones are dropped),
  // barycentric weights of its second and third vertex, and the interpolated uv (0 if none).
  struct Detail {
    std::size_t triangle = 0;
    double b1 = 0, b2 = 0;
    Vec2 uv;
  };
  bool intersect_detail(const Ray& ray, double tmin, double tmax, Hit& hit, Detail& d) const;

  // Every triangle, tested one by one (the oracle for the BVH in tests).
  bool intersect_brute_force(const Ray& ray, double tmin, double tmax, Hit& hit) const;

 protected:
  bool contains(const Vec3& p) const override;

 private:
  struct Tri {  // precomputed for the intersection test, in BVH order
    Vec3 a, e1, e2;
    std::uint32_t source;  // index into tris_
  };
  void build_bvh();
  // Visits every triangle whose leaf box the ray enters before `tmax` (which f may lower).
  template <class F>
  void traverse(const Ray& ray, double tmin, double& tmax, F&& f) const;
  void fill_hit(const Ray& ray, std::uint32_t source, double t, double b1, double b2,
                Hit& hit) const;

  std::vector<Vec3> positions_, normals_;
  std::vector<Vec2> uvs_;
  std::vector<MeshTriangle> tris_;
  std::vector<Vec3> flat_normals_;
  std::vector<Tri> bvh_tris_;
  accel::Bvh bvh_;
  std::uint32_t part_count_ = 1;
  std::optional<Vec3> inside_vector_;
  BBox bounds_;
};

}  // namespace strale::shapes
