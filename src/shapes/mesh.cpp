#include "shapes/mesh.h"

#include <algorithm>
#include <cmath>

#include "shapes/triangle.h"

namespace strale::shapes {

Mesh::Mesh(MeshInput in)
    : Shape(ShapeKind::Mesh),
      positions_(std::move(in.positions)),
      normals_(std::move(in.normals)),
      uvs_(std::move(in.uvs)),
      inside_vector_(in.inside_vector) {
  for (Vec3& n : normals_)
    if (length_squared(n) > 0) n = normalize(n);
  tris_.reserve(in.triangles.size());
  for (const MeshTriangle& t : in.triangles) {
    Vec3 n =
        cross(positions_[t.v[1]] - positions_[t.v[0]], positions_[t.v[2]] - positions_[t.v[0]]);
    if (!(length_squared(n) > 0)) continue;
    tris_.push_back(t);
    flat_normals_.push_back(normalize(n));
  }
  part_count_ = std::max<std::uint32_t>(in.part_count, 1);
  if (inside_vector_ && length_squared(*inside_vector_) > 0)
    inside_vector_ = normalize(*inside_vector_);
  else
    inside_vector_.reset();
  build_bvh();
}

Mesh::~Mesh() = default;

void Mesh::build_bvh() {
  std::vector<BBox> boxes(tris_.size());
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    for (std::uint32_t v : tris_[i].v) boxes[i].extend(positions_[v]);
    bounds_.extend(boxes[i]);
  }
  bvh_ = accel::Bvh(boxes, 4);
  bvh_tris_.reserve(tris_.size());
  for (std::uint32_t i : bvh_.order()) {
    const MeshTriangle& t = tris_[i];
    Vec3 a = positions_[t.v[0]];
    bvh_tris_.push_back({a, positions_[t.v[1]] - a, positions_[t.v[2]] - a, i});
  }
}

template <class F>
void Mesh::traverse(const Ray& ray, double tmin, double& tmax, F&& f) const {
  accel::RayInfo ri(ray);
  bvh_.nearest(ri, tmin, tmax, [&](std::uint32_t slot, double&) {
    f(bvh_tris_[slot]);
    return false;  // f lowers tmax itself
  });
}

void Mesh::fill_hit(const Ray&, std::uint32_t source, double t, double b1, double b2,
                    Hit& hit) const {
  const MeshTriangle& tri = tris_[source];
  hit.t = t;
  hit.normal = flat_normals_[source];
  if (tri.n[0] >= 0) {
    Vec3 n = normals_[tri.n[0]] * (1 - b1 - b2) + normals_[tri.n[1]] * b1 + normals_[tri.n[2]] * b2;
    if (length_squared(n) > 0) hit.normal = normalize(n);
  }
  hit.shape = this;
  hit.part = tri.part < part_count_ ? tri.part : 0;
  hit.uv = tri.uv[0] >= 0
               ? uvs_[tri.uv[0]] * (1 - b1 - b2) + uvs_[tri.uv[1]] * b1 + uvs_[tri.uv[2]] * b2
               : Vec2{};
}

bool Mesh::intersect_detail(const Ray& ray, double tmin, double tmax, Hit& hit, Detail& d) const {
  bool found = false;
  double best_t = tmax, best_b1 = 0, best_b2 = 0;
  std::uint32_t best = 0;
  traverse(ray, tmin, tmax, [&](const Tri& tr) {
    double t, u, v;
    if (Triangle::hit_uv(tr.a, tr.e1, tr.e2, ray, tmin, best_t, t, u, v)) {
      found = true;
      best_t = tmax = t;
      best_b1 = u, best_b2 = v;
      best = tr.source;
    }
  });
  if (!found) return false;
  fill_hit(ray, best, best_t, best_b1, best_b2, hit);
  d.triangle = best;
  d.b1 = best_b1;
  d.b2 = best_b2;
  d.uv = hit.uv;
  return true;
}

bool Mesh::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  Detail d;
  return intersect_detail(ray, tmin, tmax, hit, d);
}

bool Mesh::intersect_brute_force(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  bool found = false;
  for (const Tri& tr : bvh_tris_) {
    double t, u, v;
    if (Triangle::hit_uv(tr.a, tr.e1, tr.e2, ray, tmin, tmax, t, u, v)) {
      found = true;
      tmax = t;
      fill_hit(ray, tr.source, t, u, v, hit);
    }
  }
  return found;
}

void Mesh::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  double tmax = BBox::kInf;
  traverse(ray, tmin, tmax, [&](const Tri& tr) {
    double t, u, v;
    if (Triangle::hit_uv(tr.a, tr.e1, tr.e2, ray, tmin, BBox::kInf, t, u, v)) {
      Hit h;
      fill_hit(ray, tr.source, t, u, v, h);
      out.push_back(h);
    }
  });
}

// POV-Ray's rule: inside when a ray from p along inside_vector crosses the surface an odd number
// of times. Crossings through a shared edge count once per triangle, as in POV-Ray.
bool Mesh::contains(const Vec3& p) const {
  if (!inside_vector_) return false;
  Ray ray{p, *inside_vector_};
  int crossings = 0;
  double tmax = BBox::kInf;
  traverse(ray, 0.0, tmax, [&](const Tri& tr) {
    double t, u, v;
    if (Triangle::hit_uv(tr.a, tr.e1, tr.e2, ray, 0.0, BBox::kInf, t, u, v)) ++crossings;
  });
  return crossings % 2 == 1;
}

}  // namespace strale::shapes
