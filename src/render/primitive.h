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
#include "shading/texture_tree.h"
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
  // interior_texture: what the surface shows where a ray meets it from inside (null: the same
  // as outside).
  const shading::Material* inside_material = nullptr;
  std::vector<const shading::Material*> parts;  // part k >= 1 (mesh2 texture_list, blob textures)
  bool blends_parts = false;  // a hit shows its shape's part_weights (a blob's textured components)
  const Interior* interior = &kVacuum;  // every object has one (POV-Ray's default: ior 1)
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

// The uv of a hit, worked out on first use only (for uv-mapped pigments and textures).
class HitUv final : public shading::UvSource {
 public:
  HitUv(const shapes::Hit& h, const math::Vec3& p) : hit_(h), p_(p) {}
  math::Vec2 uv() const override {
    if (!known_) uv_ = hit_.shape->uv_of(hit_, p_), known_ = true;
    return uv_;
  }

 private:
  const shapes::Hit& hit_;
  math::Vec3 p_;
  mutable math::Vec2 uv_;
  mutable bool known_ = false;
};

// A layer's pigment at world point p (with filter and transmit); `surface` (normal and ray)
// serves the slope and aoi patterns.
inline scene::Color layer_pigment(const shading::Material& m, const math::Vec3& p,
                                  const shading::UvSource& uv,
                                  const shading::SurfaceInfo* surface = nullptr) {
  return m.pigment->evaluate(p, m.pigment->needs_uv() ? uv.uv() : math::Vec2{}, surface);
}

// The colour (with filter and transmit) at world point p of a hit on this material: its
// pigment, or for a layered or patterned texture the colour its layers show together (what
// classical radiosity takes as one element's colour).
scene::Color textured_color(const shading::Material& m, const math::Vec3& p,
                            const shading::UvSource& uv,
                            const shading::SurfaceInfo* surface = nullptr);
inline scene::Color pigment_at(const shading::Material& m, const shapes::Hit& h,
                               const math::Vec3& p, const shading::SurfaceInfo* surface = nullptr) {
  HitUv uv(h, p);
  return m.texture ? textured_color(m, p, uv, surface) : layer_pigment(m, p, uv, surface);
}

// What the surface lets through per channel (shadow rays and transmittance): filter and
// transmit of its pigment, or of each layer in turn from the top.
shading::Rgb see_through(const shading::Material& m, const shapes::Hit& h, const math::Vec3& p);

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
  // How many interiors the ray is in.
  int depth() const { return n_; }

 private:
  struct Entry {
    const Interior* interior;
    bool hollow;
  };
  Entry entries_[kMax];
  int n_ = 0;
  int solids_ = 0;
};

// A ray meeting the surface of an object whose interior is `obj` (kVacuum if it has none of
// its own; `by_side` then says whether the ray comes from outside), inside `media`.
struct Crossing {
  bool entering;
  double n_from, n_to;  // the indices of refraction on the ray's side and beyond
  double fresnel_ior;   // the ratio fresnel reflection takes (>= 1, either way through)
};
Crossing crossing_at(const Interior* obj, bool by_side, const InteriorStack& media);

}  // namespace strale::render
