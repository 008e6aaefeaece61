#include "render/atmosphere.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "functions/internal/noise.h"

namespace strale::render {

using math::Ray;
using math::Vec3;
using shading::Rgb;

namespace {

double grey(const Rgb& c) {
  return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;  // POV-Ray's greyscale weights
}

// The integral of the ground fog's density over heights [lo, hi] (relative to fog_offset):
// 1 below 0, 1 / (1 + (h / alt)^2) above, whose integral is alt * atan(h / alt).
double ground_integral(double lo, double hi, double alt) {
  double sum = 0;
  if (lo < 0) sum += std::min(hi, 0.0) - lo;
  if (hi > 0 && alt > 0) {
    double a = std::max(lo, 0.0);
    sum += alt * (std::atan(hi / alt) - std::atan(a / alt));
  }
  return sum;
}

double ground_density(double h, double alt) {
  if (h <= 0) return 1;
  return alt > 0 ? 1 / (1 + (h / alt) * (h / alt)) : 0;
}

}  // namespace

Atmosphere::Atmosphere(const scene::Scene& sc, const shading::PigmentContext& pigments) {
  if (const auto& s = sc.sky_sphere) {
    // Evaluated at the direction turned into the sky's space, so no transform is baked in.
    for (const auto& p : s->pigments)
      sky_.push_back(std::make_unique<shading::Pigment>(p.get(), math::Transform{}, pigments));
    sky_inverse_ = s->transform.inverse();
    emission_ = Rgb(s->emission);
  }
  for (const auto& r : sc.rainbows) {
    if (!r || r->width <= 0 || r->color_map.empty() || length(r->direction) == 0) continue;
    RainbowArc a;
    a.direction = normalize(r->direction);
    Vec3 side = cross(r->up, a.direction);
    if (length(side) == 0) side = cross(Vec3{1, 0, 0}, a.direction);
    if (length(side) == 0) side = cross(Vec3{0, 1, 0}, a.direction);
    a.right = normalize(side);
    a.up = normalize(cross(a.direction, a.right));
    a.angle = r->angle;
    a.width = r->width;
    a.distance = r->distance;
    a.jitter = r->jitter;
    a.half_arc = r->arc_angle / 2;
    a.half_falloff = r->falloff_angle / 2;
    for (const auto& e : r->color_map) a.color_map.emplace_back(e.value, e.color);
    rainbows_.push_back(std::move(a));
  }
  for (const auto& f : sc.fogs) {
    if (!f || std::fabs(f->distance) <= 1e-10) continue;  // POV-Ray: a zero distance is no fog
    FogLayer l;
    l.type = f->fog_type;
    l.distance = f->distance;
    l.color = f->color;
    l.offset = f->fog_offset;
    l.alt = f->fog_alt;
    double n = length(f->up);
    l.up = n > 0 ? f->up / n : Vec3{0, 1, 0};
    l.turbulence = f->turbulence;
    l.turb_depth = f->turb_depth;
    l.omega = f->omega;
    l.lambda = f->lambda;
    l.octaves = std::clamp(f->octaves, 1, 10);  // POV-Ray's bounds
    l.noise_generator = sc.settings.noise_generator;
    l.to_fog = f->transform.inverse();
    fogs_.push_back(l);
  }
}

// Layers from the top (the last written) down: each shows its colour where it is opaque and
// lets the rest through, unfiltered between layers; the background below is filtered by the
// product of the layers' filter colours (measured against POV-Ray 3.7).
Rgb Atmosphere::sky(const Vec3& dir, const Rgb& background, double& see_through) const {
  Vec3 p = sky_inverse_.vector(dir);
  Rgb col, filter{1, 1, 1};
  double filter_amount = 1, transmit = 1, through = 1;
  for (auto it = sky_.rbegin(); it != sky_.rend(); ++it) {
    scene::Color c = (*it)->evaluate(p);
    col += Rgb(c) * (through * (1 - c.f - c.t));
    filter = filter * Rgb(c);
    filter_amount *= c.f;
    transmit *= c.t;
    through *= c.f + c.t;
    if (std::fabs(through) < 1e-10) break;
  }
  Rgb behind = filter * filter_amount + Rgb{transmit, transmit, transmit};
  see_through = grey(behind);
  return col * emission_ + behind * background;
}

namespace {

scene::Color map_color(const std::vector<std::pair<double, scene::Color>>& map, double v) {
  if (v <= map.front().first) return map.front().second;
  for (size_t i = 1; i < map.size(); ++i) {
    if (v > map[i].first) continue;
    double span = map[i].first - map[i - 1].first;
    double t = span > 0 ? (v - map[i - 1].first) / span : 1;
    const scene::Color &a = map[i - 1].second, &b = map[i].second;
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
            a.f + (b.f - a.f) * t, a.t + (b.t - a.t) * t};
  }
  return map.back().second;
}

// A repeatable number in [-1, 1] for a direction (the rainbow's jitter).
double direction_noise(const Vec3& d) {
  uint64_t h = 1469598103934665603ull;
  for (double c : {d.x, d.y, d.z}) {
    int64_t q = static_cast<int64_t>(std::llround(c * 1e6));
    h = (h ^ static_cast<uint64_t>(q)) * 1099511628211ull;
  }
  h ^= h >> 29;
  return static_cast<double>(h % 2000001) / 1000000.0 - 1;
}

}  // namespace

// Measured against POV-Ray 3.7: the index is (angle to the direction - (angle - width/2)) /
// width; x = max(exp(-depth/distance), transmit) faded toward 1 past falloff_angle/2 by a
// smoothstep that ends at arc_angle/2; with k = filter (1 - x) the colour is
// (1 - x) R + x ((1 - k) + k R) C.
void Atmosphere::rainbow(const Ray& ray, double depth, Rgb& colour, double& transmit) const {
  double len = length(ray.direction);
  Vec3 d = ray.direction / len;
  for (const RainbowArc& a : rainbows_) {
    double cos_a = std::clamp(dot(d, a.direction), -1.0, 1.0);
    double angle = std::acos(cos_a) * 180 / std::numbers::pi;
    double index = (angle - (a.angle - a.width / 2)) / a.width;
    if (a.jitter != 0) index += a.jitter * direction_noise(d);
    if (index < 0 || index > 1) continue;
    double fade = 1;
    if (a.half_arc < 180) {
      double around = std::fabs(std::atan2(dot(d, a.right), dot(d, a.up))) * 180 / std::numbers::pi;
      if (around > a.half_arc) continue;
      if (around > a.half_falloff && a.half_arc > a.half_falloff) {
        double t = (a.half_arc - around) / (a.half_arc - a.half_falloff);
        fade = t * t * (3 - 2 * t);
      }
    }
    scene::Color c = map_color(a.color_map, index);
    double x = a.distance != 0 ? std::exp(-depth * len / a.distance) : 0;
    x = std::max(x, c.t);
    x = 1 - fade * (1 - x);
    double k = c.f * (1 - x);
    Rgb pass = (Rgb{1 - k, 1 - k, 1 - k} + Rgb(c) * k) * x;
    colour = Rgb(c) * (1 - x) + pass * colour;
    transmit *= grey(pass);
  }
}

void Atmosphere::atmosphere(const Ray& ray, double depth, Rgb& colour, double& transmit) const {
  if (!rainbows_.empty()) rainbow(ray, depth, colour, transmit);
  fog(ray, depth, colour, transmit);
}

double Atmosphere::fog_transmittance(const FogLayer& f, const Ray& ray, double depth) {
  double len = length(ray.direction);
  double d = depth * len;  // depth is in ray parameter units when the direction is not unit
  double optical = d;
  if (f.type == 2) {
    double h0 = dot(ray.origin, f.up) - f.offset;
    double k = dot(ray.direction, f.up) / len;  // height gained per unit of distance
    if (std::fabs(k) < 1e-12) {
      optical = d * ground_density(h0, f.alt);
    } else {
      double h1 = h0 + k * d;
      optical = ground_integral(std::min(h0, h1), std::max(h0, h1), f.alt) / std::fabs(k);
    }
  }
  if (f.turbulence.x != 0 || f.turbulence.y != 0 || f.turbulence.z != 0) {
    // The nearer the stretch's end, the more the turbulence thins it (none for a miss).
    Vec3 p = f.to_fog.point(ray.at(depth / 2));
    p = Vec3{p.x * f.turbulence.x, p.y * f.turbulence.y, p.z * f.turbulence.z};
    double k = std::exp(-d / f.distance);  // the stretch's length, not its optical depth
    optical *= 1 - k * std::min(1.0, fog_turbulence(f, p) * f.turb_depth);
  }
  return std::exp(-optical / f.distance);
}

// Scalar turbulence in [0, 1]: octaves of noise, each omega times weaker at lambda times the
// frequency, normalised by the weights' sum.
double Atmosphere::fog_turbulence(const FogLayer& f, const Vec3& p) {
  double sum = 0, weight = 1, total = 0, scale = 1;
  for (int i = 0; i < f.octaves; ++i) {
    sum += weight *
           functions::internal::noise01(p.x * scale, p.y * scale, p.z * scale, f.noise_generator);
    total += weight;
    weight *= f.omega;
    scale *= f.lambda;
  }
  return total > 0 ? sum / total : 0;
}

// POV-Ray's blend over all fogs: each fog of transmittance x (at least its transmit) adds
// (1 - x) of its colour and passes x of the light behind, of which `filter` is tinted by it.
void Atmosphere::fog(const Ray& ray, double depth, Rgb& colour, double& transmit,
                     bool shadow) const {
  if (fogs_.empty()) return;
  Rgb att{1, 1, 1}, sum;
  for (const FogLayer& f : fogs_) {
    double x = fog_transmittance(f, ray, depth);
    if (x < f.color.t) x = f.color.t;
    Rgb tint = Rgb{1 - f.color.f, 1 - f.color.f, 1 - f.color.f} + Rgb(f.color) * f.color.f;
    att = att * tint * x;
    if (!shadow) sum += Rgb(f.color) * (1 - x);
  }
  colour = sum + att * colour;
  transmit *= grey(att);
}

}  // namespace strale::render
