#include "render/light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/sampling.h"

namespace strale::render {

namespace {
// Smooth step from 0 at `edge0` to 1 at `edge1`, POV-Ray's spot light edge.
double smooth_edge(double x, double edge0, double edge1) {
  double t = (x - edge0) / (edge1 - edge0);
  return t * t * (3 - 2 * t);
}
}  // namespace

Light::Light(const scene::Light& l)
    : kind_(l.kind),
      location_(l.location),
      color_(l.color),
      fade_distance_(l.fade_distance),
      fade_power_(l.fade_power),
      shadowless_(l.shadowless),
      media_attenuation_(l.media_attenuation) {
  Vec3 axis = l.point_at - l.location;
  axis_ = length(axis) > 0 ? normalize(axis) : Vec3{0, 0, 1};
  direction_ = -axis_;
  constexpr double deg = std::numbers::pi / 180;
  cos_radius_ = std::cos(l.radius * deg);
  cos_falloff_ = std::cos(l.falloff * deg);
  tightness_ = l.tightness;
  // A cylinder light's radius and falloff are distances from its axis (measured with povray:
  // tests/render/pov/cylinder_light.pov).
  radius_ = l.radius;
  falloff_ = l.falloff;
  if (l.area && l.size1 >= 1 && l.size2 >= 1) {
    n1_ = l.size1;
    n2_ = l.size2;
    axis1_ = l.axis1;
    axis2_ = l.axis2;
    adaptive_ = l.adaptive ? std::max(0, *l.adaptive) : -1;
    jitter_ = l.jitter;
    circular_ = l.circular;
    orient_ = l.orient;
    area_illumination_ = l.area_illumination;
    for (int j = 0; j < n2_; ++j)
      for (int i = 0; i < n1_; ++i) grid_.push_back(grid_position(i, j, 0));
  }
}

double Light::cone(const Vec3& p, const Vec3& to_light) const {
  if (kind_ == scene::LightKind::Spot) {
    double cos_a = -dot(to_light, axis_);
    if (cos_a < cos_falloff_) return 0;
    double att = tightness_ > 0 ? std::pow(cos_a, tightness_) : 1;
    if (cos_a < cos_radius_ && cos_radius_ > cos_falloff_)
      att *= smooth_edge(cos_a, cos_falloff_, cos_radius_);
    return att;
  }
  if (kind_ == scene::LightKind::Cylinder) {
    Vec3 v = p - location_;
    double along = dot(v, axis_);
    if (along < 0) return 0;  // behind the light
    double d = length(v - axis_ * along);
    if (d > falloff_) return 0;
    double att = 1;
    if (tightness_ > 0 && falloff_ > 0) att = std::pow(std::max(0.0, 1 - d / falloff_), tightness_);
    if (d > radius_ && falloff_ > radius_) att *= smooth_edge(d, falloff_, radius_);
    return att;
  }
  return 1;
}

LightSample Light::toward(const Vec3& p, const Vec3& q, bool with_color) const {
  LightSample s;
  s.position = q;
  if (kind_ == scene::LightKind::Parallel) {
    // Every point is lit from the same direction; shadows are looked for only between the
    // point and the plane through the light (none for points beyond it).
    s.to_light = direction_;
    s.dist = std::max(0.0, dot(q - p, direction_));
    s.color = color_;
    return s;
  }
  Vec3 d = q - p;
  s.dist = length(d);
  s.to_light = s.dist > 0 ? d / s.dist : Vec3{0, 1, 0};
  if (!with_color) return s;
  double att = cone(p, s.to_light);
  if (att > 0 && fade_power_ > 0 && fade_distance_ > 0)
    att *= 2 / (1 + std::pow(s.dist / fade_distance_, fade_power_));
  s.color = color_ * att;
  return s;
}

LightSample Light::center(const Vec3& p) const {
  return toward(p, location_);
}

Light::Axes Light::axes(const Vec3& p) const {
  if (!orient_) return {axis1_, axis2_};
  // The light turns to face p: its axes become perpendicular to the line to p, keeping their
  // lengths.
  Vec3 w = location_ - p;
  if (!(length_squared(w) > 0)) return {axis1_, axis2_};
  w = normalize(w);
  Vec3 h = std::fabs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 u = normalize(cross(h, w));
  Vec3 v = cross(w, u);
  return {u * length(axis1_), v * length(axis2_)};
}

math::Vec2 Light::grid_position(int i, int j, uint64_t key) const {
  // The first and last samples on the light's edges.
  double s = n1_ > 1 ? double(i) / (n1_ - 1) - 0.5 : 0;
  double t = n2_ > 1 ? double(j) / (n2_ - 1) - 0.5 : 0;
  if (jitter_) {
    uint64_t k = mix64(key ^ (uint64_t(i) << 32 | uint32_t(j)));
    if (n1_ > 1) s += (unit_random(k) - 0.5) / (n1_ - 1);
    if (n2_ > 1) t += (unit_random(k ^ 0x5bd1e995u) - 0.5) / (n2_ - 1);
  }
  if (circular_) {
    // The square grid stretched onto the disc it encloses, ring by ring.
    double m = std::max(std::fabs(s), std::fabs(t)), r = std::sqrt(s * s + t * t);
    if (r > 0) s *= m / r, t *= m / r;
  }
  return {s, t};
}

Vec3 Light::point(const Axes& ax, int i, int j, uint64_t key) const {
  if (!is_area()) return location_;
  math::Vec2 g = jitter_ ? grid_position(i, j, key) : grid_[size_t(j) * n1_ + i];
  return location_ + ax.a1 * g.x + ax.a2 * g.y;
}

LightSample Light::sample(const Vec3& p, const Axes& ax, int i, int j, uint64_t key) const {
  return toward(p, point(ax, i, j, key));
}

LightSample Light::shadow_ray(const Vec3& p, const Axes& ax, int i, int j, uint64_t key) const {
  return toward(p, point(ax, i, j, key), false);
}

}  // namespace strale::render
