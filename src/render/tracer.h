// The recursive ray tracer: nearest hits through the BVH and the unbounded shapes, POV-Ray's
// local illumination with shadows, reflection, and transparency (filter / transmit, refraction by
// the interior's ior), bounded by max_trace_level and adc_bailout.
#pragma once

#include <vector>

#include "accel/bvh.h"
#include "render/build.h"
#include "shading/rgb.h"
#include "shapes/shape.h"

namespace strale::render {

struct ThreadStats {
  long long rays = 0, shadow_rays = 0, shadow_hits = 0, reflected = 0, refracted = 0;
  int max_level = 0;
  shapes::TestCounters tests;
  void add(const ThreadStats& o);
};

struct TraceResult {
  shading::Rgb color;
  double alpha = 1;  // 0 where only a transparent background is seen
};

class Tracer {
 public:
  explicit Tracer(const RenderScene& scene);

  enum class RayKind { Camera, Reflected, Transmitted };
  // Colour seen along a ray; level 1 is a primary ray, weight its contribution to the pixel.
  // Camera rays skip no_image shapes, reflected rays no_reflection shapes.
  // `inside`: how many solid (not hollow) objects the ray starts in; POV-Ray draws fog only
  // along rays inside none. -1: a camera ray (the scene knows where the camera is).
  TraceResult trace(const math::Ray& ray, int level, double weight, ThreadStats& st,
                    RayKind kind = RayKind::Camera, int inside = -1);

  // Nearest hit, or false. `primary` skips no_image shapes, `reflected` no_reflection ones.
  bool nearest(const math::Ray& ray, double tmin, double tmax, shapes::Hit& hit, ThreadStats& st,
               int skip_mode = 0) const;

 private:
  shading::Rgb shade(const math::Ray& ray, const shapes::Hit& hit, int level, double weight,
                     ThreadStats& st, double& alpha, int inside);
  // Fraction of the light that reaches p along the unit vector dir over distance dist.
  shading::Rgb light_through(const math::Vec3& p, const math::Vec3& dir, double dist,
                             size_t light_index, ThreadStats& st);
  shading::Rgb light_colour_at(const LightInfo& l, const math::Vec3& p, math::Vec3& to_light,
                               double& dist) const;

  const RenderScene& scene_;
  std::vector<const shapes::Shape*> shadow_cache_;  // last opaque occluder per light
};

// Start distance for rays leaving a surface point: relative to the point's magnitude, so that
// spawned rays never find the surface they leave.
double spawn_epsilon(const math::Vec3& p);

}  // namespace strale::render
