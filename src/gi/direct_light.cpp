#include "gi/direct_light.h"

#include <cmath>
#include <numbers>

namespace strale::gi {

double spot_factor(const scene::Light& light, double cos_axis) {
  if (cos_axis <= 0) return 0;
  double f = light.tightness > 0 ? std::pow(cos_axis, light.tightness) : 1.0;
  const double deg = std::numbers::pi / 180;
  const double cos_radius = std::cos(light.radius * deg), cos_falloff = std::cos(light.falloff * deg);
  // POV-Ray keeps the smooth edge only for a positive radius cosine.
  if (cos_radius > 0) {
    if (cos_axis < cos_falloff) return 0;
    if (cos_axis < cos_radius && cos_radius > cos_falloff) {
      const double t = (cos_axis - cos_falloff) / (cos_radius - cos_falloff);
      f *= t * t * (3 - 2 * t);
    }
  }
  return f;
}

namespace {

double fade(const scene::Light& l, double distance) {
  if (l.fade_power > 0 && l.fade_distance > 0)
    return 2 / (1 + std::pow(distance / l.fade_distance, l.fade_power));
  return 1;
}

}  // namespace

std::vector<Rgb> direct_light(const Model& model, const std::vector<scene::Light>& lights,
                              const Visibility& visibility,
                              const std::function<void(const std::string&)>& warn) {
  std::vector<Rgb> h(model.size());
  double extent = 0;
  for (const Vec3& v : model.vertices) extent = std::max(extent, length(v));
  bool said_cylinder = false;
  for (const scene::Light& l : lights) {
    if (l.kind == scene::LightKind::Cylinder && !said_cylinder && warn) {
      warn(l.where.str() + ": warning: radiosity lights a cylinder light as a spotlight");
      said_cylinder = true;
    }
    const Rgb colour{l.color.r, l.color.g, l.color.b};
    const bool spot = l.kind == scene::LightKind::Spot || l.kind == scene::LightKind::Cylinder;
    const bool parallel = l.kind == scene::LightKind::Parallel;
    const Vec3 axis = normalize(l.point_at - l.location);
    // The points of an area light (one for the others).
    std::vector<Vec3> points;
    const int n1 = l.area ? std::max(1, l.size1) : 1, n2 = l.area ? std::max(1, l.size2) : 1;
    for (int i = 0; i < n1; ++i) {
      for (int j = 0; j < n2; ++j) {
        const double s = n1 > 1 ? double(i) / (n1 - 1) - 0.5 : 0;
        const double t = n2 > 1 ? double(j) / (n2 - 1) - 0.5 : 0;
        points.push_back(l.location + l.axis1 * s + l.axis2 * t);
      }
    }
    for (Index e = 0; e < model.size(); ++e) {
      const Element& el = model.elements[e];
      const Vec3 x = el.center + el.normal * (1e-7 * (1 + std::sqrt(el.area)));
      auto light_at = [&](const Vec3& p, bool& seen) {
        Vec3 to = parallel ? -axis : p - x;
        const double d = parallel ? 0 : length(to);
        to = normalize(to);
        const double c = dot(el.normal, to);
        if (c <= 0) {
          seen = false;
          return 0.0;
        }
        const Vec3 far = parallel ? x + to * (4 * extent + 1) : p;
        seen = l.shadowless || visibility.visible(x, far, 1e-9);
        double f = c * (parallel ? 1.0 : fade(l, d));
        if (spot) f *= spot_factor(l, dot(-to, axis));
        return f;
      };
      double amount = 0;
      if (points.size() == 1 || !l.area_illumination) {
        bool unused;
        amount = light_at(l.location, unused);
        if (amount > 0 && !l.shadowless) {
          int seen = 0;
          for (const Vec3& p : points) {
            bool s;
            light_at(p, s);
            seen += s;
          }
          amount *= double(seen) / points.size();
        }
      } else {
        for (const Vec3& p : points) {
          bool s;
          const double a = light_at(p, s);
          if (s) amount += a;
        }
        amount /= points.size();
      }
      if (amount > 0) h[e] += colour * amount;
    }
  }
  return h;
}

}  // namespace strale::gi
