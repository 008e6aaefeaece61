// POV-Ray's height_field: heights over the unit square x, z in [0, 1] on a grid of samples, two
// triangles per cell (split along the cell's (0, 0)-(1, 1) diagonal), flat or with normals
// interpolated from the grid (smooth). Drawn as a world-space triangle mesh; inside is below
// the surface over the square. Cells wholly below water_level are left out.
#pragma once

#include <memory>
#include <vector>

#include "math/matrix.h"
#include "shapes/mesh.h"
#include "shapes/shape.h"

namespace strale::shapes {

struct HeightGrid {
  int nx = 0, nz = 0;          // samples along x and z (at least 2 each)
  std::vector<double> height;  // nx * nz, row-major in z: height[iz * nx + ix], in [0, 1]
  double at(int ix, int iz) const { return height[size_t(iz) * nx + ix]; }
};

class HeightField final : public Shape {
 public:
  // `to_world`: the height field's space (unit square) to world.
  HeightField(HeightGrid grid, const math::Transform& to_world, bool smooth, double water_level);

  // A ray along a grid line can slip between two triangles' edges; a miss is retried once with
  // the ray moved by a hair (about 1e-9 of its scale), so traces over a regular grid hit.
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  void intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const override;
  BBox bounds() const override { return mesh_->bounds(); }
  void set_tag(uint32_t t) override {
    tag = t;
    mesh_->set_tag(t);  // hits name the mesh
  }
  // The surface's height at (x, z) of the unit square, on the triangles drawn.
  double surface_height(double x, double z) const;
  std::size_t triangle_count() const { return mesh_->triangle_count(); }

 protected:
  bool contains(const Vec3& p) const override;

 private:
  HeightGrid grid_;
  math::Transform to_world_;
  std::unique_ptr<Mesh> mesh_;
};

}  // namespace strale::shapes
