// What a ray meets besides objects, as POV-Ray 3.7 draws it: the sky_sphere seen by rays that
// miss, and fog along every ray (not shadow rays) outside solid objects.
#pragma once

#include <memory>
#include <vector>

#include "math/ray.h"
#include "scene/description.h"
#include "shading/pigment.h"
#include "shading/rgb.h"

namespace strale::render {

// The depth POV-Ray gives a ray that hits nothing, for its fog (measured: exp(-2) at distance
// 1e10).
constexpr double kMissDepth = 2e10;

struct FogLayer {
  int type = 1;  // 2: ground fog; anything else constant
  double distance = 1;
  scene::Color color;  // with filter and transmit
  double offset = 0, alt = 0;
  math::Vec3 up{0, 1, 0};  // unit
  // Turbulence (zero: none): read once at the middle of the fogged stretch, in fog space
  // scaled by it, it thins the fog there (POV-Ray's rule; Strale's own noise).
  math::Vec3 turbulence;
  double turb_depth = 0.5, omega = 0.5, lambda = 2;
  int octaves = 6, noise_generator = 2;
  math::Transform to_fog;  // world to fog space
};

struct RainbowArc {
  math::Vec3 direction{0, 0, 1};           // unit: the centre of the bow
  math::Vec3 up{0, 1, 0}, right{1, 0, 0};  // unit, across direction: arc angles start at up
  double angle = 0, width = 0, distance = 1e7, jitter = 0;
  double half_arc = 180, half_falloff = 180;  // degrees either side of up
  std::vector<std::pair<double, scene::Color>> color_map;
};

class Atmosphere {
 public:
  Atmosphere() = default;
  Atmosphere(const scene::Scene& scene, const shading::PigmentContext& pigments);

  bool has_sky() const { return !sky_.empty(); }
  bool has_fog() const { return !fogs_.empty() || !rainbows_.empty(); }

  // The sky along the unit direction dir, over `background` (what shows through the layers);
  // `see_through` receives the fraction of the background that shows (grey).
  shading::Rgb sky(const math::Vec3& dir, const shading::Rgb& background,
                   double& see_through) const;

  // Fogs the colour seen along ray over `depth` (world units; kMissDepth for a miss);
  // `transmit` is multiplied by what of it still shows (grey). A shadow ray (light toward a
  // surface) is only dimmed: the fog adds no colour of its own.
  void fog(const math::Ray& ray, double depth, shading::Rgb& colour, double& transmit,
           bool shadow = false) const;

  // Rainbows, then fogs, along ray over depth, as fog() (rainbows are fog-like bands).
  void atmosphere(const math::Ray& ray, double depth, shading::Rgb& colour, double& transmit) const;
  void rainbow(const math::Ray& ray, double depth, shading::Rgb& colour, double& transmit) const;

  // The fraction of light passing one fog over depth, before its transmit floor (tests).
  static double fog_transmittance(const FogLayer& f, const math::Ray& ray, double depth);
  static double fog_turbulence(const FogLayer& f, const math::Vec3& fog_point);

 private:
  std::vector<std::unique_ptr<shading::Pigment>> sky_;  // bottom first
  math::Transform sky_inverse_;
  shading::Rgb emission_{1, 1, 1};
  std::vector<FogLayer> fogs_;
  std::vector<RainbowArc> rainbows_;
};

}  // namespace strale::render
