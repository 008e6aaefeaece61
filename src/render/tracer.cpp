#include "render/tracer.h"

#include <algorithm>
#include <cmath>

#include "shading/lighting.h"
#include "shading/material.h"

namespace strale::render {

using math::Ray;
using math::Vec3;
using shading::Rgb;
using shapes::Hit;
using shapes::Shape;

void ThreadStats::add(const ThreadStats& o) {
  rays += o.rays;
  shadow_rays += o.shadow_rays;
  shadow_hits += o.shadow_hits;
  reflected += o.reflected;
  refracted += o.refracted;
  max_level = std::max(max_level, o.max_level);
  for (int i = 0; i < int(shapes::ShapeKind::Count); ++i) {
    tests.tests[i] += o.tests.tests[i];
    tests.hits[i] += o.tests.hits[i];
  }
  tests.bbox_tests += o.tests.bbox_tests;
}

double spawn_epsilon(const Vec3& p) {
  double m = std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z)));
  return shapes::kMinT * std::max(1.0, m * 1e-3);
}

Tracer::Tracer(const RenderScene& scene)
    : scene_(scene), shadow_cache_(scene.lights.size(), nullptr) {}

bool Tracer::nearest(const Ray& ray, double tmin, double tmax, Hit& hit, ThreadStats& st,
                     int skip_mode) const {
  bool found = false;
  auto skip = [&](const Hit& h) {
    return (skip_mode == 1 && h.shape->no_image) || (skip_mode == 2 && h.shape->no_reflection);
  };
  // Flag-skipping needs a retry past the skipped surface; rare, so done by re-querying.
  double lo = tmin;
  for (int guard = 0; guard < 64; ++guard) {
    found = false;
    double hi = tmax;
    for (const Shape* s : scene_.unbounded) {
      ++st.tests.tests[int(s->kind())];
      if (s->intersect(ray, lo, hi, hit)) {
        ++st.tests.hits[int(s->kind())];
        hi = hit.t;
        found = true;
      }
    }
    if (!scene_.bvh.empty()) {
      accel::RayInfo ri(ray);
      if (scene_.bvh.intersect(ri, lo, hi, hit, &st.tests)) found = true;
    }
    if (!found || skip_mode == 0 || !skip(hit)) return found;
    lo = hit.t;
  }
  return false;
}

Rgb Tracer::light_colour_at(const LightInfo& l, const Vec3& p, Vec3& to_light, double& dist) const {
  Rgb c = l.color;
  if (l.kind == scene::LightKind::Parallel) {
    // POV-Ray's parallel light: every point is lit from the same direction; shadows are looked
    // for only between the point and the plane through location (none for points beyond it).
    to_light = l.direction;
    dist = std::max(0.0, dot(l.location - p, to_light));
    return c;
  }
  Vec3 d = l.location - p;
  dist = length(d);
  to_light = dist > 0 ? d / dist : Vec3{0, 1, 0};
  if (l.kind == scene::LightKind::Spot || l.kind == scene::LightKind::Cylinder) {
    double cos_a = -dot(to_light, l.spot_axis);
    if (cos_a < l.cos_falloff) return {};
    double att = l.tightness > 0 ? std::pow(cos_a, l.tightness) : 1;
    if (cos_a < l.cos_radius && l.cos_radius > l.cos_falloff) {
      double t = (cos_a - l.cos_falloff) / (l.cos_radius - l.cos_falloff);
      att *= t * t * (3 - 2 * t);
    }
    c *= att;
  }
  if (l.fade_power > 0 && l.fade_distance > 0) {
    c *= 2 / (1 + std::pow(dist / l.fade_distance, l.fade_power));
  }
  return c;
}

Rgb Tracer::light_through(const Vec3& p, const Vec3& dir, double dist, size_t li, ThreadStats& st) {
  ++st.shadow_rays;
  Ray ray{p, dir};
  double tmin = spawn_epsilon(p);
  double tmax = dist - tmin;
  // POV-Ray-style cache: the last opaque occluder of this light is likely to block again.
  Hit h;
  if (const Shape* c = shadow_cache_[li]) {
    if (c->intersect(ray, tmin, tmax, h) && !h.shape->no_shadow && h.shape->material->opaque) {
      ++st.shadow_hits;
      return {};
    }
  }
  bool transparent = false;
  const Shape* blocker = nullptr;
  auto opaque = [&](const Hit& hit, const Shape* top) {
    if (hit.shape->no_shadow) return false;
    if (!hit.shape->material->opaque) {
      const shading::Pigment& pig = *hit.shape->material->pigment;
      Vec3 at = ray.at(hit.t);
      const auto& col =
          pig.evaluate(at, pig.needs_uv() ? hit.shape->uv_of(hit, at) : shading::Vec2{});
      if (col.f + col.t > 0) {
        transparent = true;
        return false;
      }
    }
    blocker = top;  // the cache re-tests in world space: never a leaf inside a transform
    return true;
  };
  bool blocked = false;
  for (const Shape* s : scene_.unbounded) {
    ++st.tests.tests[int(s->kind())];
    if (s->intersect(ray, tmin, tmax, h)) {
      ++st.tests.hits[int(s->kind())];
      if (opaque(h, s)) {
        blocked = true;
        blocker = s;
        break;
      }
    }
  }
  if (!blocked && !scene_.bvh.empty()) {
    accel::RayInfo ri(ray);
    blocked = scene_.bvh.occluded(ri, tmin, tmax, opaque, &st.tests);
  }
  if (blocked) {
    // Remember the top-level occluder: the next shadow ray of this light tests it first.
    shadow_cache_[li] = blocker;
    ++st.shadow_hits;
    return {};
  }
  if (!transparent) return {1, 1, 1};
  // Transparent occluders: walk the hits in order and filter the light at each surface.
  Rgb f{1, 1, 1};
  double lo = tmin;
  for (int guard = 0; guard < 256; ++guard) {
    if (!nearest(ray, lo, tmax, h, st)) break;
    lo = h.t + spawn_epsilon(ray.at(h.t));
    if (h.shape->no_shadow) continue;
    const shading::Pigment& pig = *h.shape->material->pigment;
    Vec3 at = ray.at(h.t);
    scene::Color col = pig.evaluate(at, pig.needs_uv() ? h.shape->uv_of(h, at) : shading::Vec2{});
    f = f * Rgb{col.f * col.r + col.t, col.f * col.g + col.t, col.f * col.b + col.t};
    if (f.max() <= 0) {
      ++st.shadow_hits;
      return {};
    }
  }
  return f;
}

TraceResult Tracer::trace(const Ray& ray, int level, double weight, ThreadStats& st, RayKind kind,
                          int inside) {
  ++st.rays;
  st.max_level = std::max(st.max_level, level);
  if (inside < 0) inside = scene_.camera_inside;
  Hit hit;
  TraceResult r;
  int skip = kind == RayKind::Camera ? 1 : kind == RayKind::Reflected ? 2 : 0;
  const Atmosphere& atm = scene_.atmosphere;
  double depth = kMissDepth;
  if (!nearest(ray, 0, math::BBox::kInf, hit, st, skip)) {
    double see_through = 1;
    r.color =
        atm.has_sky() ? atm.sky(ray.direction, scene_.background, see_through) : scene_.background;
    r.alpha = 1;
    if (scene_.output_alpha) {
      // POV-Ray with +UA: colours are premultiplied by alpha until the image is written.
      r.alpha = 1 - scene_.background_transmit * see_through;
      r.color *= r.alpha;
    }
  } else {
    r.color = shade(ray, hit, level, weight, st, r.alpha, inside);
    depth = hit.t;
  }
  if (atm.has_fog() && inside == 0) {
    double transmit = 1 - r.alpha;
    atm.atmosphere(ray, depth, r.color, transmit);
    r.alpha = 1 - transmit;
  }
  return r;
}

Rgb Tracer::shade(const Ray& ray, const Hit& hit, int level, double weight, ThreadStats& st,
                  double& alpha, int inside) {
  const shading::Material& mat = *hit.shape->material;
  const scene::Finish& fin = mat.finish;
  Vec3 p = ray.at(hit.t);
  Vec3 n = hit.normal;
  bool entering = dot(n, ray.direction) < 0;
  if (!entering) n = -n;  // shade the side facing the viewer
  // uv only for the hit being shaded, and only when the pigment is uv-mapped.
  scene::Color pc = mat.pigment->evaluate(
      p, mat.pigment->needs_uv() ? hit.shape->uv_of(hit, p) : shading::Vec2{});
  Rgb pig{pc.r, pc.g, pc.b};
  double transmit_all = std::clamp(pc.f + pc.t, 0.0, 1.0);
  double opacity = 1 - transmit_all;

  Rgb col = Rgb(fin.ambient) * pig * Rgb(scene_.settings.ambient_light) + Rgb(fin.emission);
  Vec3 to_eye = -ray.direction;
  double cos_i = dot(to_eye, n);
  Vec3 refl_dir = ray.direction + n * (2 * cos_i);
  const bool highlights = mat.highlights;
  const int group = hit.shape->light_group;
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    const LightInfo& l = scene_.lights[i];
    if (l.group != group && (l.group != 0 || !scene_.group_global_lights[group])) continue;
    Vec3 to_light;
    double dist;
    Rgb lc = light_colour_at(l, p, to_light, dist);
    if (lc.is_zero()) continue;
    double cos_nl = dot(n, to_light);
    if (cos_nl <= 0) continue;
    if (!l.shadowless) {
      Rgb through = light_through(p, to_light, dist, i, st);
      if (through.is_zero()) continue;
      lc = lc * through;
    }
    if (l.media_attenuation && inside == 0 && scene_.atmosphere.has_fog()) {
      double unused = 1;  // media_attenuation: the fog dims the light on its way
      scene_.atmosphere.fog(Ray{p, to_light}, dist, lc, unused, true);
    }
    double d = shading::diffuse_factor(fin, cos_nl);
    if (d > 0) col += lc * pig * d;
    if (highlights) {
      double h = shading::phong_factor(fin, refl_dir, to_light) +
                 shading::specular_factor(fin, n, to_eye, to_light);
      if (h > 0) col += shading::highlight_color(fin.metallic, cos_nl, lc, pig) * h;
    }
  }
  col *= opacity;

  int max_level = scene_.settings.max_trace_level;
  double bailout = scene_.settings.adc_bailout;
  if (level < max_level) {
    Rgb refl = mat.reflective ? shading::reflectivity(fin, cos_i, mat.ior, pig) : Rgb{};
    if (!refl.is_zero()) {
      double w = weight * refl.max();
      if (w >= bailout) {
        ++st.reflected;
        Vec3 e = n * spawn_epsilon(p);
        TraceResult rr = trace(Ray{p + e, refl_dir}, level + 1, w, st, RayKind::Reflected, inside);
        col += refl * rr.color;
      }
    }
    if (transmit_all > 0) {
      Rgb tf{pc.f * pig.r + pc.t, pc.f * pig.g + pc.t, pc.f * pig.b + pc.t};
      double w = weight * tf.max();
      if (w >= bailout) {
        Vec3 dir = ray.direction;
        if (mat.has_interior && mat.ior != 1) {
          double eta = entering ? 1 / mat.ior : mat.ior;
          double k = 1 - eta * eta * (1 - cos_i * cos_i);
          if (k < 0) {
            dir = refl_dir;  // total internal reflection
          } else {
            dir = normalize(ray.direction * eta + n * (eta * cos_i - std::sqrt(k)));
          }
        }
        ++st.refracted;
        Vec3 e = n * spawn_epsilon(p);
        bool through = dot(dir, n) < 0;
        // Through the surface: into a solid or out of it (total reflection stays on this side);
        // a hollow object's inside is outside for the fog.
        int next_inside = !through || hit.shape->hollow ? inside
                          : entering                    ? inside + 1
                                                        : std::max(0, inside - 1);
        TraceResult tr = trace(Ray{through ? p - e : p + e, dir}, level + 1, w, st,
                               RayKind::Transmitted, next_inside);
        col += tf * tr.color;
        alpha = 1 - transmit_all * (1 - tr.alpha);
      }
    }
  }
  return col;
}

}  // namespace strale::render
