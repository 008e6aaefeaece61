// The creation step: scene::Scene (plain data) to the objects the tracer uses. Transforms are
// baked into the shapes where the shape can absorb them, bounds are computed, finite shapes go
// into the BVH and unbounded ones beside it, and unsupported features are reported once each.
//
// Texture spaces: a texture's pattern space is its pigment's transform, then the texture's own
// transform, then the transforms of the object that carries the texture and of its parents
// (Object::transform, local to world). A child without a texture inherits its parent's
// material, in the parent's texture space.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "accel/bvh.h"
#include "render/atmosphere.h"
#include "render/camera.h"
#include "scene/description.h"
#include "shading/material.h"
#include "shading/rgb.h"
#include "shapes/shape.h"

namespace strale::render {

struct LightInfo {
  scene::LightKind kind = scene::LightKind::Point;
  math::Vec3 location;
  math::Vec3 direction;  // parallel lights: unit vector from the scene toward the light
  shading::Rgb color;
  bool shadowless = false;
  double fade_distance = 0, fade_power = 0;
  // Spot lights: unit axis from the light toward point_at, and cosines of the cone angles.
  math::Vec3 spot_axis;
  double cos_radius = 1, cos_falloff = 1, tightness = 0;
  bool media_attenuation = false;  // fog dims its light on the way (POV-Ray: shadow rays)
  int group = 0;  // a light_group's index in RenderScene::group_global_lights; 0: the scene's
};

struct RenderScene {
  std::vector<std::unique_ptr<shapes::Shape>> roots;
  std::vector<std::unique_ptr<shading::Material>> materials;
  accel::Bvh bvh;
  std::vector<const shapes::Shape*> unbounded;
  std::vector<LightInfo> lights;
  shading::Rgb background;
  double background_transmit = 0;
  // +UA: the background's transmit makes it see-through (alpha) instead of being ignored.
  bool output_alpha = false;
  scene::GlobalSettings settings;
  CameraModel camera{scene::Camera{}};
  size_t finite_count = 0;
  Atmosphere atmosphere;  // sky_sphere and fog
  // Per light_group (index 0 stands for the scene): whether the scene's lights light it too.
  std::vector<bool> group_global_lights{true};
  int camera_inside = 0;  // solid (not hollow) objects holding the camera: no fog along its rays
};

// Builds the render objects; `warn` receives one line per unsupported feature (may be empty).
std::unique_ptr<RenderScene> build_scene(const scene::Scene& scene,
                                         const std::function<void(const std::string&)>& warn);

// Whether the upper 3x3 of a transform is a uniform scale times a rotation (or reflection);
// gives the scale factor.
bool is_similarity(const math::Transform& t, double& scale);

}  // namespace strale::render
