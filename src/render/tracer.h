// The recursive ray tracer: nearest hits from the scene geometry, POV-Ray's local illumination
// with shadows from every light's samples, reflection, and transparency (filter / transmit,
// refraction between the media of the interior stack), bounded by max_trace_level and
// adc_bailout.
#pragma once

#include <vector>

#include "render/build.h"
#include "render/primitive.h"
#include "render/radiosity_state.h"
#include "render/spawn.h"
#include "render/surface_point.h"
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
  double alpha = 1;           // 0 where only a transparent background is seen
  double depth = kMissDepth;  // distance to the hit (radiosity's harmonic mean distance)
};

// Radiosity rays skip no_radiosity objects.
enum class RayKind { Camera, Reflected, Transmitted, Radiosity };

class Tracer {
 public:
  explicit Tracer(const RenderScene& scene);

  // Colour seen along a ray; level 1 is a primary ray, weight its contribution to the pixel.
  // Camera rays skip no_image objects, reflected rays no_reflection ones. `media`: the
  // interiors the ray starts in (null: a camera ray, in the camera's).
  TraceResult trace(const math::Ray& ray, int level, double weight, ThreadStats& st,
                    RayKind kind = RayKind::Camera, const InteriorStack* media = nullptr);
  // The radiosity bounce and unmerged samples of this tracer (render/radiosity.h).
  RadiosityState& radiosity_state() { return radiosity_; }

 private:
  shading::Rgb shade(const math::Ray& ray, const SurfacePoint& sp, int level, double weight,
                     ThreadStats& st, double& alpha, const InteriorStack& media);
  // What the lights give a surface point: POV-Ray dims the diffuse part by the surface's
  // transparency but never its highlights (a clear glass sphere still shines).
  struct Lit {
    shading::Rgb diffuse, highlight;
  };
  // One layer of the surface as the lights see it: its finish, its (perturbed) normal and its
  // pigment; the lights add to `lit`.
  struct LitLayer {
    const shading::Material* material;
    math::Vec3 normal;
    shading::Rgb pig;
    Lit lit;
    double irid_thickness = 0;  // the film under irid { } at this point
  };
  // The light arriving from every light that reaches sp, on each of `n` layers (a plain
  // texture has one; the shadow rays are shared).
  // `points`: area lights as points at their centres, as POV-Ray 3.7 lights what radiosity
  // rays hit (measured: one shadow test per light per radiosity ray, docs/povray-radiosity.md);
  // shade() asks it below a radiosity sample (a bounce deeper than the camera's).
  void direct_light(const math::Ray& ray, const SurfacePoint& sp, LitLayer* layers, int n,
                    const InteriorStack& media, ThreadStats& st, bool points = false);
  // One light's terms for light colour lc arriving along to_light, added to the layer's lit
  // (its highlights only when `highlights`: shadowless lights give none).
  void local_terms(const math::Vec3& to_eye, const math::Vec3& to_light, shading::Rgb lc,
                   LitLayer& layer, bool highlights) const;
  // shade() for layered, patterned and mapped textures (shading/texture_tree.h).
  shading::Rgb shade_textured(const math::Ray& ray, const SurfacePoint& sp, int level,
                              double weight, ThreadStats& st, double& alpha,
                              const InteriorStack& media);
  // Transmittance from p to one light sample (0: in shadow), with the light's shadow cache.
  shading::Rgb shadow(const math::Vec3& p, const LightSample& s, size_t light_index,
                      ThreadStats& st);
  // The visible fraction of a light (per channel) from p: every sample, or POV-Ray's adaptive
  // corners (render/light_visibility.cpp).
  shading::Rgb visibility(const Light& l, size_t light_index, const math::Vec3& p,
                          uint64_t jitter_key, ThreadStats& st);

  const RenderScene& scene_;
  std::vector<const shapes::Shape*> shadow_cache_;  // last opaque occluder per light
  RadiosityState radiosity_;
  shading::Rgb irid_wavelength_;  // global_settings { irid_wavelength }
};

}  // namespace strale::render
