// What the renderer knows of each object besides its geometry: the material it wears, the
// interior it encloses, its flags and its light group. Every leaf shape names its primitive by
// Shape::tag (set by the creation step); a hit finds its primitive through it, and a part of a
// mesh or blob (Hit::part) its own material.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/source_location.h"
#include "shading/material.h"
#include "shading/rgb.h"
#include "shading/surface_patterns.h"
#include "shapes/shape.h"

namespace strale::render {

// An object's interior as the tracer uses it (scene::Interior, checked): the medium a ray is in
// once it has entered the object.
struct Interior {
  double ior = 1.0;
  // Light travelling d inside is attenuated toward fade_color (POV-Ray 3.7's fade).
  double fade_distance = 0, fade_power = 0;
  shading::Rgb fade_color;
  bool fades() const { return fade_distance > 0 && fade_power > 0; }
  // The colour factor after travelling `d` inside.
  shading::Rgb fade(double d) const;
};

// The vacuum (or air) every ray starts in unless the camera is inside an object.
inline const Interior kVacuum{};

struct Primitive {
  const shading::Material* material = nullptr;  // part 0
  std::vector<const shading::Material*> parts;  // part k >= 1 (mesh2 texture_list, blob textures)
  const Interior* interior = &kVacuum;          // every object has one (POV-Ray's default: ior 1)
  bool no_shadow = false, no_reflection = false, no_image = false;
  bool hollow = false;              // fog and media go on inside it
  bool no_radiosity = false;        // radiosity rays do not see it
  double radiosity_importance = 1;  // radiosity { importance }: scales the sample's ray count
  int light_group = 0;              // lit only by this light_group's lights; 0: by the scene's
  const scene::SourceLocation* where = nullptr;

  const shading::Material& material_of(uint32_t part) const {
    return part > 0 && part <= parts.size() && parts[part - 1] ? *parts[part - 1] : *material;
  }
};

// The pigment's colour (with filter and transmit) at world point p of a hit on this material;
// the hit's uv is worked out only for uv-mapped pigments; `surface` (normal and ray) serves the
// slope and aoi patterns.
inline scene::Color pigment_at(const shading::Material& m, const shapes::Hit& h,
                               const math::Vec3& p, const shading::SurfaceInfo* surface = nullptr) {
  return m.pigment->evaluate(p, m.pigment->needs_uv() ? h.shape->uv_of(h, p) : math::Vec2{},
                             surface);
}

// The interiors a ray is inside, innermost last: each entry is an object's interior that the
// ray crossed inward (children of a CSG share their parent's, so a merge is one medium). A ray
// leaving an object takes its interior off wherever it stands, so overlapping objects need not
// nest properly.
class InteriorStack {
 public:
  static constexpr int kMax = 16;
  // The medium the ray is in now.
  const Interior& medium() const { return n_ ? *entries_[n_ - 1].interior : kVacuum; }
  // Solid (not hollow) objects the ray is in: POV-Ray draws fog only along rays inside none.
  int solids() const { return solids_; }
  bool contains(const Interior* i) const;
  // Past kMax nested objects the innermost are not recorded (their ior still applies once).
  void push(const Interior* i, bool hollow);
  void remove(const Interior* i);
  // The medium the ray would be in once it left `i`.
  const Interior& medium_without(const Interior* i) const;

 private:
  struct Entry {
    const Interior* interior;
    bool hollow;
  };
  Entry entries_[kMax];
  int n_ = 0;
  int solids_ = 0;
};

}  // namespace strale::render
