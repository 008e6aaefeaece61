// POV-Ray's light sources behind one interface: seen from a surface point, a light is a grid of
// samples (1 x 1 for point, spot, cylinder and parallel lights; size1 x size2 for area lights),
// each with a position, a direction, a distance and the colour that arrives (spot cone,
// cylinder, fade_distance/fade_power applied) before shadows. The tracer integrates over the
// grid (render/light_visibility.h): shadows from every sample, or POV-Ray's adaptive corners.
#pragma once

#include <cstdint>
#include <vector>

#include "math/vec.h"
#include "scene/description.h"
#include "shading/rgb.h"

namespace strale::render {

using math::Vec3;

struct LightSample {
  Vec3 position;  // the sample's point (parallel lights: on the plane through the location)
  Vec3 to_light;  // unit, from the surface point
  double dist = 0;  // how far a shadow ray goes
  shading::Rgb color;  // arriving at the point, before shadows; zero outside a spot's cone
};

class Light {
 public:
  // `l` in world space. Area lights need size1, size2 >= 1 (the language checks them).
  explicit Light(const scene::Light& l);

  // The sample grid (1 x 1 but for area lights).
  int size1() const { return n1_; }
  int size2() const { return n2_; }
  bool is_area() const { return n1_ * n2_ > 1; }
  // Each sample brings this fraction of the light's colour.
  double sample_weight() const { return 1.0 / (n1_ * n2_); }
  // POV-Ray's `adaptive N` (sampling starts from the corners after N forced splits); -1: every
  // sample is tested.
  int adaptive() const { return adaptive_; }
  bool area_illumination() const { return area_illumination_; }
  bool shadowless() const { return shadowless_; }
  bool media_attenuation() const { return media_attenuation_; }
  int group = 0;  // a light_group's index (RenderScene::group_global_lights); 0: the scene's

  // The light seen from p as one point at its centre, with the whole light's colour.
  LightSample center(const Vec3& p) const;
  // An area light's axes as seen from p (orient turns them to face p): work out once per point.
  struct Axes {
    Vec3 a1, a2;
  };
  Axes axes(const Vec3& p) const;
  // Sample (i, j) of the grid seen from p, with the whole light's colour (the caller weighs
  // it). `jitter_key` varies the jittered position per shaded point, deterministically.
  LightSample sample(const Vec3& p, const Axes& axes, int i, int j, uint64_t jitter_key) const;
  // The same sample's point, direction and distance only (no colour): what a shadow ray needs.
  LightSample shadow_ray(const Vec3& p, const Axes& axes, int i, int j, uint64_t jitter_key) const;

 private:
  LightSample toward(const Vec3& p, const Vec3& q, bool with_color = true) const;
  Vec3 point(const Axes& axes, int i, int j, uint64_t key) const;
  // Grid position of sample (i, j) in [-1/2, 1/2]^2, jittered by `key` when jitter is on.
  math::Vec2 grid_position(int i, int j, uint64_t key) const;
  double cone(const Vec3& p, const Vec3& to_light) const;

  scene::LightKind kind_;
  Vec3 location_;
  shading::Rgb color_;
  Vec3 axis_;       // spot and cylinder: unit, from the light toward point_at
  Vec3 direction_;  // parallel: unit, from the scene toward the light
  double cos_radius_ = 1, cos_falloff_ = 1, tightness_ = 0;  // spot
  double radius_ = 0, falloff_ = 0;                          // cylinder, in units
  double fade_distance_ = 0, fade_power_ = 0;
  bool shadowless_ = false, media_attenuation_ = false;
  // Area lights.
  int n1_ = 1, n2_ = 1;
  Vec3 axis1_, axis2_;
  int adaptive_ = -1;
  bool jitter_ = false, circular_ = false, orient_ = false, area_illumination_ = false;
  std::vector<math::Vec2> grid_;  // unjittered grid positions, row by row (circular applied)
};

}  // namespace strale::render
