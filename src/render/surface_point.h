// A shaded hit, built once: every shading term reads its point, normals, side, primitive and
// material from here, and its pigment is evaluated on first use only.
#pragma once

#include <optional>

#include "math/ray.h"
#include "render/primitive.h"
#include "shapes/shape.h"

namespace strale::render {

struct SurfacePoint {
  SurfacePoint(const math::Ray& ray, const shapes::Hit& h, const Primitive& prim)
      : hit(h), primitive(prim), material(prim.material_of(h.part)) {
    surface = {h.normal, normalize(ray.direction)};
    p = ray.at(h.t);
    entering = dot(h.normal, ray.direction) < 0;
    geometric_normal = entering ? h.normal : -h.normal;  // the side facing the viewer
    normal = geometric_normal;  // normal { } will perturb this one only
  }

  // The pigment's colour with filter and transmit at p.
  const scene::Color& pigment() const {
    if (!pigment_) pigment_ = pigment_at(material, hit, p, &surface);
    return *pigment_;
  }

  const shapes::Hit& hit;
  const Primitive& primitive;
  const shading::Material& material;
  math::Vec3 p;
  math::Vec3 geometric_normal;  // unit, toward the viewer
  math::Vec3 normal;            // the shading normal, unit, toward the viewer
  bool entering = true;         // the ray comes from outside the object
  // The hit's own normal and the ray, for the slope and aoi patterns.
  shading::SurfaceInfo surface;

 private:
  mutable std::optional<scene::Color> pigment_;
};

}  // namespace strale::render
