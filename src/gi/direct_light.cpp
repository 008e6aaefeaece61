#include "gi/direct_light.h"

#include <cmath>
#include <numbers>

namespace strale::gi {

double spot_factor(const scene::Light& light, double cos_axis) {
  if (cos_axis <= 0) return 0;
  double f = light.tightness > 0 ? std::pow(cos_axis, light.tightness) : 1.0;
  const double deg = std::numbers::pi / 180;
  const double cos_radius = std::cos(light.radius * deg),
               cos_falloff = std::cos(light.falloff * deg);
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

Rgb direct_light_at(const Vec3& x, const Vec3& n, const std::vector<scene::Light>& lights,
                    const Visibility& visibility, double extent) {
  Rgb h;
  for (const scene::Light& l : lights) {
    const Rgb colour{l.color.r, l.color.g, l.color.b};
    const bool spot = l.kind == scene::LightKind::Spot || l.kind == scene::LightKind::Cylinder;
    const bool parallel = l.kind == scene::LightKind::Parallel;
    const Vec3 axis = normalize(l.point_at - l.location);
    // The points of an area light (one for the others).
    const int n1 = l.area ? std::max(1, l.size1) : 1, n2 = l.area ? std::max(1, l.size2) : 1;
    auto light_at = [&](const Vec3& p, bool& seen) {
      Vec3 to = parallel ? -axis : p - x;
      const double d = parallel ? 0 : length(to);
      to = normalize(to);
      const double c = dot(n, to);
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
    auto point = [&](int i, int j) {
      const double s = n1 > 1 ? double(i) / (n1 - 1) - 0.5 : 0;
      const double t = n2 > 1 ? double(j) / (n2 - 1) - 0.5 : 0;
      return l.location + l.axis1 * s + l.axis2 * t;
    };
    double amount = 0;
    const int count = n1 * n2;
    if (count == 1 || !l.area_illumination) {
      // Lit as from the centre; an area light's grid only softens the shadow.
      bool unused;
      amount = light_at(l.location, unused);
      if (amount > 0 && !l.shadowless) {
        int seen = 0;
        for (int i = 0; i < n1; ++i)
          for (int j = 0; j < n2; ++j) {
            bool s;
            light_at(point(i, j), s);
            seen += s;
          }
        amount *= double(seen) / count;
      }
    } else {
      for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j) {
          bool s;
          const double a = light_at(point(i, j), s);
          if (s) amount += a;
        }
      amount /= count;
    }
    if (amount > 0) h += colour * amount;
  }
  return h;
}

std::vector<Rgb> direct_light(const Model& model, const std::vector<scene::Light>& lights,
                              const Visibility& visibility,
                              const std::function<void(const std::string&)>& warn) {
  std::vector<Rgb> h(model.size());
  double extent = 0;
  for (const Vec3& v : model.vertices) extent = std::max(extent, length(v));
  for (const scene::Light& l : lights) {
    if (l.kind == scene::LightKind::Cylinder && warn) {
      warn(l.where.str() + ": warning: radiosity lights a cylinder light as a spotlight");
      break;
    }
  }
  for (Index e = 0; e < model.size(); ++e) {
    const Element& el = model.elements[e];
    const Vec3 x = el.center + el.normal * (1e-7 * (1 + std::sqrt(el.area)));
    h[e] = direct_light_at(x, el.normal, lights, visibility, extent);
  }
  return h;
}

}  // namespace strale::gi
