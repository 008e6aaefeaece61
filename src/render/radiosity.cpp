#include "render/radiosity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "render/radiosity_sampling.h"
#include "render/spawn.h"
#include "render/surface_point.h"
#include "render/tracer.h"

namespace strale::render {

using math::Vec3;
using shading::Rgb;

Radiosity::Radiosity(const Settings& s, const Vec3& eye, bool brute_force)
    : s_(s), eye_(eye), brute_(brute_force) {
  s_.error_bound = s_.error_bound > 0 ? s_.error_bound : 1.8;
  bound_ = s_.error_bound;
  insert_bound_ = s_.error_bound;
  caches_.resize(size_t(std::max(1, s_.recursion_limit)));
}

size_t Radiosity::samples() const {
  size_t n = 0;
  for (const auto& c : caches_) n += c.size();
  return n;
}

void Radiosity::merge(const std::vector<IrradianceCache>& local) {
  for (size_t b = 0; b < local.size() && b < caches_.size(); ++b)
    for (const IrradianceSample& s : local[b].samples())
      caches_[b].insert(s, insert_bound_ * depth_scale(int(b)));
}

void Radiosity::restore(const std::vector<std::vector<IrradianceSample>>& per_bounce) {
  for (auto& c : caches_) c.clear();
  for (size_t b = 0; b < per_bounce.size() && b < caches_.size(); ++b)
    for (const IrradianceSample& s : per_bounce[b])
      caches_[b].insert(s, insert_bound_ * depth_scale(int(b)));
}

bool Radiosity::covered(const std::vector<IrradianceCache>& local, const Vec3& p,
                        const Vec3& n) const {
  const double bound = bound_;
  const int wanted = std::max(1, min_found_);
  int found = 0;
  bool weighs = false;
  return caches_[0].enough(p, n, bound, wanted, found, weighs) ||
         local[0].enough(p, n, bound, wanted, found, weighs);
}

bool Radiosity::reuse(const std::vector<IrradianceCache>* local, int bounce, const Vec3& p,
                      const Vec3& n, Rgb& out) const {
  // The nearest_count best by weight; ties by the order found, the same on every thread.
  BestSamples found(s_.nearest_count);
  const double bound = bound_ * depth_scale(bounce);
  caches_[size_t(bounce)].find(p, n, bound, found);
  if (local) (*local)[size_t(bounce)].find(p, n, bound, found);
  // The pretrace's demand for nearest_count samples holds for the camera's points only.
  if (found.offered() < (bounce == 0 ? std::max(1, min_found_) : 1)) return false;
  Rgb sum;
  double wsum = 0;
  for (const auto& f : found) {
    // Ward's weight eased to zero at the bound, 1 / error - 1 / bound = (1 - error / bound) /
    // error, so a sample fades in rather than pops; within half the bound the divisor stays
    // at half the bound, so near a sample its neighbours still weigh (1 / error alone gives
    // the nearest sample's value, and its noise, all around it: splotches at low counts;
    // measured in docs/povray-radiosity.md).
    const double err = 1 / f.weight;
    double w = (1 - err / bound) / std::max(err, bound / 2);
    sum += f.sample->at(p, n) * w;
    wsum += w;
  }
  if (!(wsum > 0)) return false;
  out = sum * (1 / wsum);
  return true;
}

IrradianceSample Radiosity::gather(Tracer& tr, const SurfacePoint& sp, const Vec3& n, int count,
                                   int level, double weight, const InteriorStack& media,
                                   ThreadStats& st) const {
  RadiosityState& rs = tr.radiosity_state();
  const Strata S(count);
  const LocalFrame F(n);
  const uint64_t key = point_key(sp.p);
  const Vec3 origin = sp.p + sp.offset_normal * spawn_epsilon(sp.p);
  const int M = S.m, N = S.n;
  // Radiance and distance per stratum, ring by ring, for the gradients (not thread_local:
  // the rays below gather samples of their own).
  std::vector<Rgb> L(size_t(M * N));
  std::vector<double> D(size_t(M * N), std::numeric_limits<double>::infinity());
  std::vector<double> sin_t(size_t(M * N), 0);
  std::vector<Vec3> dirs(size_t(M * N));
  const double gray = std::clamp(s_.gray_threshold, 0.0, 1.0);
  double inv_dist = 0;
  Rgb sum;
  ++rs.bounce;
  const double saved_weight = rs.path_weight;
  rs.path_weight = weight;
  const double ray_weight = weight / (M * N);
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < N; ++k) {
      const size_t i = size_t(j * N + k);
      double u = unit_random(key + 2 * i), v = unit_random(key + 2 * i + 1);
      double st_ = 0;
      Vec3 l = S.local(j, k, u, v, st_);
      Vec3 dir = F.to_world(l.x, l.y, l.z);
      // Rays that would start below the true surface (a shading normal tilted away) skip.
      if (dot(dir, sp.geometric_normal) <= 0) continue;
      ++rs.rays;
      // POV-Ray's files keep the light of rays in the pretrace separate; one trace here.
      TraceResult r =
          tr.trace(math::Ray{origin, dir}, level + 1, ray_weight, st, RayKind::Radiosity, &media);
      Rgb c = r.color;
      if (gray > 0) {
        double g = (c.r + c.g + c.b) / 3;
        c = c * (1 - gray) + Rgb{g, g, g} * gray;
      }
      if (s_.max_sample > 0) {
        double m = c.max();
        if (m > s_.max_sample) c *= s_.max_sample / m;
      }
      L[i] = c;
      D[i] = r.depth;
      sin_t[i] = st_;
      dirs[i] = dir;
      sum += c;
      if (std::isfinite(r.depth) && r.depth > 0) inv_dist += 1 / r.depth;
    }
  --rs.bounce;
  rs.path_weight = saved_weight;
  ++rs.samples_taken;
  IrradianceSample smp;
  smp.p = sp.p;
  smp.n = n;
  const double K = double(M * N);
  smp.e = sum * (1 / K);
  // Reuse radius: the harmonic mean distance, within minimum_reuse and maximum_reuse of the
  // distance from the eye (POV-Ray's screen-relative limits).
  const double eye_dist = std::max(length(sp.p - eye_), 1e-9);
  const double rmin = std::max(s_.minimum_reuse, 1e-6) * eye_dist;
  const double rmax = std::max(s_.maximum_reuse, s_.minimum_reuse) * eye_dist;
  double r = inv_dist > 0 ? K / inv_dist : rmax;
  smp.r = std::clamp(r, rmin, rmax);

  // Ward and Heckbert's gradients (1992), scaled to the mean radiance (their E / pi).
  for (int c = 0; c < 3; ++c) smp.rot[c] = smp.tr[c] = Vec3{};
  auto ch = [](const Rgb& x, int c) { return c == 0 ? x.r : c == 1 ? x.g : x.b; };
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < N; ++k) {
      const size_t i = size_t(j * N + k);
      double cos_t = std::sqrt(std::max(1e-4, 1 - sin_t[i] * sin_t[i]));
      // Rotation: d(mean)/d(turn) = mean of L (n x w) / cos(theta).
      Vec3 axis = cross(n, dirs[i]) * (1 / (cos_t * K));
      for (int c = 0; c < 3; ++c) smp.rot[c] += axis * ch(L[i], c);
    }
  const double pi = std::numbers::pi;
  for (int k = 0; k < N; ++k) {
    const double phi_c = 2 * pi * (k + 0.5) / N, phi_b = 2 * pi * k / N;
    const Vec3 u_k = F.to_world(std::cos(phi_c), std::sin(phi_c), 0);
    const Vec3 v_b = F.to_world(-std::sin(phi_b), std::cos(phi_b), 0);
    const int km = (k + N - 1) % N;
    for (int j = 0; j < M; ++j) {
      const size_t i = size_t(j * N + k);
      const double s_lo = std::sqrt(double(j) / M), s_hi = std::sqrt(double(j + 1) / M);
      // Across the ring boundary below this stratum.
      if (j > 0) {
        const size_t a = size_t((j - 1) * N + k);
        double rmin_d = std::min(D[i], D[a]);
        if (std::isfinite(rmin_d) && rmin_d > 0) {
          double f = (2 * pi / N) * s_lo * (1 - s_lo * s_lo) / rmin_d / pi;
          for (int c = 0; c < 3; ++c) smp.tr[c] += u_k * (f * (ch(L[i], c) - ch(L[a], c)));
        }
      }
      // Across the sector boundary before this stratum.
      const size_t b = size_t(j * N + km);
      double rmin_d = std::min(D[i], D[b]);
      if (std::isfinite(rmin_d) && rmin_d > 0) {
        double f = (s_hi - s_lo) / rmin_d / pi;
        for (int c = 0; c < 3; ++c) smp.tr[c] += v_b * (f * (ch(L[i], c) - ch(L[b], c)));
      }
    }
  }
  return smp;
}

Rgb Radiosity::ambient(Tracer& tr, const SurfacePoint& sp, int level, double weight,
                       const InteriorStack& media, ThreadStats& st) const {
  const scene::Finish& fin = sp.material.finish;
  Rgb a = diffuse_light(tr, sp, level, weight, media, st) * fin.diffuse;
  if (legacy_) a += Rgb(fin.ambient) * ambient_light_;
  return a;
}

Rgb Radiosity::diffuse_light(Tracer& tr, const SurfacePoint& sp, int level, double weight,
                             const InteriorStack& media, ThreadStats& st) const {
  RadiosityState& rs = tr.radiosity_state();
  const int bounce = rs.bounce;
  if (bounce >= s_.recursion_limit) return {};
  // Deeper bounces stop once they can change the pixel by less than adc_bailout.
  const double path = bounce == 0 ? weight : rs.path_weight;
  if (bounce > 0 && path < s_.adc_bailout) return {};
  const Vec3& n = s_.normal ? sp.normal : sp.geometric_normal;
  const double importance = sp.primitive.radiosity_importance;
  // Each bounce shoots half the rays of the one above (POV-Ray 3.7's statistics: cornell.pov's
  // count 200 gives 200 rays a sample at depth 0, 100 at depth 1, 50 at depth 2).
  const int count =
      std::max(1, int(std::lround(std::max(1, s_.count) * importance / double(1 << bounce))));
  const double w = path * std::max(0.0, s_.brightness) * sp.material.finish.diffuse;
  Rgb e;
  if (brute_) {
    e = gather(tr, sp, n, count, level, w, media, st).e;
  } else if (bounce == 0 && rs.local) {
    // A pass that fills the cache throws its pixels away: at the camera's points it only asks
    // whether a sample is wanted.
    if (!covered(*rs.local, sp.p, n)) {
      IrradianceSample smp = gather(tr, sp, n, count, level, w, media, st);
      // Neighbour clamping, at the camera's points: a radius no larger than a neighbour's
      // plus the distance to it.
      smp.r = caches_[0].clamp_radius(smp.p, smp.r, insert_bound_);
      smp.r = (*rs.local)[0].clamp_radius(smp.p, smp.r, insert_bound_);
      e = smp.e;
      (*rs.local)[0].insert(smp, insert_bound_);
    }
  } else if (!reuse(rs.local, bounce, sp.p, n, e)) {
    IrradianceSample smp = gather(tr, sp, n, count, level, w, media, st);
    e = smp.e;
    if (rs.local) (*rs.local)[size_t(bounce)].insert(smp, insert_bound_ * depth_scale(bounce));
  }
  return e * s_.brightness;
}

}  // namespace strale::render
