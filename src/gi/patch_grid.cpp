#include "gi/patch_grid.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace strale::gi {

int divisions(double length, double element_size) {
  if (!(element_size > 0)) return 1;
  const double n = std::ceil(length / element_size - 1e-9);
  return int(std::clamp(n, 1.0, 1e6));
}

int add_quad(Model& model, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int nu,
             int nv, const PatchMaterial& m) {
  const Index base = Index(model.vertices.size());
  for (int j = 0; j <= nv; ++j) {
    const double t = double(j) / nv;
    const Vec3 left = lerp(a, d, t), right = lerp(b, c, t);
    for (int i = 0; i <= nu; ++i) model.vertices.push_back(lerp(left, right, double(i) / nu));
  }
  int added = 0;
  auto at = [&](int i, int j) { return base + Index(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      added += model.add_element({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)},
                                 m.emission, m.reflectance, m.surface, m.occludes);
    }
  }
  return added;
}

int add_parallelogram(Model& model, const Vec3& origin, const Vec3& u, const Vec3& v, int nu,
                      int nv, const PatchMaterial& m) {
  return add_quad(model, origin, origin + u, origin + u + v, origin + v, nu, nv, m);
}

int add_triangle(Model& model, const Vec3& a, const Vec3& b, const Vec3& c, int n,
                 const PatchMaterial& m) {
  // Row j (0..n) from edge ab towards c holds n - j + 1 points.
  const Index base = Index(model.vertices.size());
  std::vector<Index> row_start(n + 2);
  for (int j = 0; j <= n; ++j) {
    row_start[j] = Index(model.vertices.size()) - base;
    for (int i = 0; i <= n - j; ++i) {
      const double s = double(i) / n, t = double(j) / n;
      model.vertices.push_back(a + (b - a) * s + (c - a) * t);
    }
  }
  auto at = [&](int i, int j) { return base + row_start[j] + Index(i); };
  int added = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n - j; ++i) {
      added += model.add_element({at(i, j), at(i + 1, j), at(i, j + 1)}, m.emission, m.reflectance,
                                 m.surface, m.occludes);
      if (i + 1 < n - j) {
        added += model.add_element({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, m.emission,
                                   m.reflectance, m.surface, m.occludes);
      }
    }
  }
  return added;
}

void weld(Model& model, Index first_vertex, Index first_element, double tolerance) {
  // Vertices hashed by their cell of size `tolerance`; a vertex merges with an earlier one in
  // its cell or a neighbouring cell.
  struct Key {
    long long x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::size_t(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_map<Key, std::vector<Index>, Hash> cells;
  std::vector<Index> remap(model.vertices.size());
  for (Index v = 0; v < remap.size(); ++v) remap[v] = v;
  const double inv = 1.0 / tolerance;
  for (Index v = first_vertex; v < model.vertices.size(); ++v) {
    const Vec3& p = model.vertices[v];
    const Key k{(long long)std::floor(p.x * inv), (long long)std::floor(p.y * inv),
                (long long)std::floor(p.z * inv)};
    Index found = v;
    for (long long dx = -1; dx <= 1 && found == v; ++dx)
      for (long long dy = -1; dy <= 1 && found == v; ++dy)
        for (long long dz = -1; dz <= 1 && found == v; ++dz) {
          auto it = cells.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == cells.end()) continue;
          for (Index w : it->second) {
            if (length_squared(model.vertices[w] - p) <= tolerance * tolerance) {
              found = w;
              break;
            }
          }
        }
    remap[v] = found;
    if (found == v) cells[k].push_back(v);
  }
  for (Index e = first_element; e < model.size(); ++e) {
    const Element& el = model.elements[e];
    for (Index k = 0; k < el.count; ++k)
      model.corners[el.first + k] = remap[model.corners[el.first + k]];
  }
}

}  // namespace strale::gi
