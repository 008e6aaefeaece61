#include "sdl/statistics.h"

#include "sdl/implicit_bounds.h"
#include "sdl/solid_bounds.h"

#include <cmath>
#include <limits>

namespace strale::sdl {

namespace {

using scene::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxFiniteVolume = 2e10;  // measured against POV-Ray 3.7's counts
constexpr double kFlatPad = 1e-3;          // discs and polygons get this half-thickness

struct Bounds {
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  bool infinite = false;
  void add(const Vec3& p) {
    lo = math::min(lo, p);
    hi = math::max(hi, p);
  }
  bool empty() const { return !infinite && lo.x > hi.x; }
};

Bounds transformed(const Bounds& b, const scene::Transform& t) {
  if (b.infinite || b.empty()) return b;
  Bounds out;
  for (int i = 0; i < 8; ++i) {
    Vec3 p{(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z};
    out.add(t.point(p));
  }
  return out;
}

Bounds infinite() {
  Bounds b;
  b.infinite = true;
  return b;
}

// A flat shape's box in its own plane, padded along the normal.
Bounds flat(const Vec3& center, const Vec3& normal, double radius) {
  Vec3 n = math::normalize(normal);
  Bounds b;
  for (int a = 0; a < 3; ++a) {
    double s = std::sqrt(std::max(0.0, 1 - n[a] * n[a]));  // extent of a circle along axis a
    double e = radius * s + kFlatPad * std::fabs(n[a]);
    b.lo[a] = center[a] - e;
    b.hi[a] = center[a] + e;
  }
  return b;
}

Bounds bounds_of(const scene::Object& o);

// The box of a round shape along base->cap: its local box [-r, r]^2 x [0, 1] in a frame on the
// axis, as POV-Ray bounds cylinders and cones (tight when the axis is along x, y or z).
void axial_box(Bounds& b, const Vec3& base, const Vec3& cap, double r) {
  Vec3 d = cap - base;
  if (math::length(d) == 0) {
    b.add(base);
    return;
  }
  Vec3 n = math::normalize(d);
  Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  Vec3 u = math::normalize(math::cross(n, helper)), v = math::cross(n, u);
  for (int i = 0; i < 8; ++i)
    b.add(base + u * ((i & 1) ? r : -r) + v * ((i & 2) ? r : -r) + ((i & 4) ? d : Vec3()));
}

// A plane along an axis bounds one side of that axis (POV-Ray's rule for CSG intersections),
// the other side when inverted; false for any other plane.
bool plane_half_space(const scene::Object& o, bool inverted, Bounds& b) {
  const auto& p = std::get<scene::Plane>(o.shape);
  Vec3 n = o.transform.normal(p.normal);
  if (!(math::length(n) > 0)) return false;
  n = math::normalize(n);
  double d = math::dot(n, o.transform.point(p.normal * (p.distance / math::length(p.normal))));
  if (inverted) n = -n, d = -d;
  for (int a = 0; a < 3; ++a) {
    int u = (a + 1) % 3, v = (a + 2) % 3;
    if (std::fabs(n[u]) < 1e-10 && std::fabs(n[v]) < 1e-10) {
      if (n[a] > 0)
        b.hi[a] = d;
      else
        b.lo[a] = -d;
      return true;
    }
  }
  return false;
}

// POV-Ray 3.7's box of an intersection (a difference is one with the later children inverted):
// the overlap of its children's boxes (csg.cpp's rule). POV-Ray inverts planes and quadrics by
// negating them, so they still bound: a plane along an axis as a half-space, and quadrics last,
// inside the box the others give. An inverted intersection becomes a merge of its inverted
// children (their boxes joined); other inverted children and height fields are skipped. An
// empty overlap leaves POV-Ray's box unbounded.
Bounds intersection_bounds(const scene::Csg& s) {
  Vec3 lo{-kInf, -kInf, -kInf}, hi{kInf, kInf, kInf};
  std::vector<std::pair<const scene::Object*, bool>> quadrics;
  for (size_t k = 0; k < s.children.size(); ++k) {
    const scene::Object& c = *s.children[k];
    bool inverted = c.inverse != (s.kind == scene::CsgKind::Difference && k > 0);
    if (std::holds_alternative<scene::HeightField>(c.shape)) continue;
    if (is_quadric(c)) {
      quadrics.emplace_back(&c, inverted);
      continue;
    }
    Bounds cb;
    if (std::holds_alternative<scene::Plane>(c.shape)) {
      cb.lo = lo, cb.hi = hi;
      if (!plane_half_space(c, inverted, cb)) continue;
    } else if (const auto* csg = std::get_if<scene::Csg>(&c.shape); csg && inverted) {
      if (csg->kind == scene::CsgKind::Union || csg->kind == scene::CsgKind::Merge) continue;
      for (const auto& g : csg->children) {
        Bounds gb = bounds_of(*g);
        if (gb.infinite)
          cb.infinite = true;
        else if (!gb.empty())
          cb.add(gb.lo), cb.add(gb.hi);
      }
      cb = transformed(cb, c.transform);
      if (cb.infinite || cb.empty()) continue;
    } else {
      if (inverted) continue;
      cb = bounds_of(c);
      if (cb.infinite || cb.empty()) continue;
    }
    lo = math::max(lo, cb.lo);
    hi = math::min(hi, cb.hi);
  }
  for (const auto& [q, inverted] : quadrics) quadric_clip_box(*q, inverted, lo, hi);
  Bounds b;
  for (int a = 0; a < 3; ++a)
    if (!(hi[a] - lo[a] <= 1e6) || lo[a] > hi[a]) b.infinite = true;  // POV-Ray's critical length
  if (!b.infinite) b.lo = lo, b.hi = hi;
  return b;
}

Bounds shape_bounds(const scene::Object& o) {
  Bounds b;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, scene::Sphere>) {
          b.add(s.center - Vec3(s.radius, s.radius, s.radius));
          b.add(s.center + Vec3(s.radius, s.radius, s.radius));
        } else if constexpr (std::is_same_v<T, scene::Plane>) {
          b = infinite();
        } else if constexpr (std::is_same_v<T, scene::Box>) {
          b.add(s.corner1);
          b.add(s.corner2);
        } else if constexpr (std::is_same_v<T, scene::Cylinder>) {
          axial_box(b, s.base, s.cap, s.radius);
        } else if constexpr (std::is_same_v<T, scene::Cone>) {
          axial_box(b, s.base, s.cap, std::max(s.base_radius, s.cap_radius));
        } else if constexpr (std::is_same_v<T, scene::Disc>) {
          b = flat(s.center, s.normal, s.radius);
        } else if constexpr (std::is_same_v<T, scene::Triangle>) {
          b.add(s.a), b.add(s.b), b.add(s.c);
        } else if constexpr (std::is_same_v<T, scene::SmoothTriangle>) {
          b.add(s.a), b.add(s.b), b.add(s.c);
        } else if constexpr (std::is_same_v<T, scene::Polygon>) {
          for (const auto& p : s.points) b.add(p);
          if (s.points.size() >= 3) {
            Vec3 n = math::cross(s.points[1] - s.points[0], s.points[2] - s.points[0]);
            if (math::length(n) > 0) {
              n = math::normalize(n);
              for (int a = 0; a < 3; ++a) {
                b.lo[a] -= kFlatPad * std::fabs(n[a]);
                b.hi[a] += kFlatPad * std::fabs(n[a]);
              }
            }
          }
        } else if constexpr (std::is_same_v<T, scene::Mesh>) {
          // The corners the triangles use (a mesh_file is read when the scene is built: no box).
          for (const auto& f : s.faces)
            for (int i : f)
              if (i >= 0 && static_cast<size_t>(i) < s.vertices.size()) b.add(s.vertices[i]);
        } else if constexpr (std::is_same_v<T, scene::NurbsSurface>) {
          // A NURBS surface lies in the convex hull of its control points (weights > 0).
          for (const auto& p : s.points)
            if (p.w > 0) b.add(Vec3(p.x / p.w, p.y / p.w, p.z / p.w));
        } else if constexpr (std::is_same_v<T, scene::SubdivisionSurface>) {
          for (const auto& p : s.points) b.add(p);  // the limit surface is inside the net's hull
        } else if constexpr (std::is_same_v<T, scene::Sweep>) {
          // The path's control hull grown by the profile's largest reach and scale.
          double reach = 0, scale = 1;
          for (const auto& p : s.profile.points)
            if (p.w > 0) reach = std::max(reach, std::hypot(p.x / p.w, p.y / p.w));
          if (s.profile.points.empty()) reach = 1;
          for (double k : s.scale) scale = std::max(scale, std::fabs(k));
          Vec3 r(reach * scale, reach * scale, reach * scale);
          for (const auto& p : s.path.points)
            if (p.w > 0) {
              Vec3 c(p.x / p.w, p.y / p.w, p.z / p.w);
              b.add(c - r), b.add(c + r);
            }
        } else if constexpr (std::is_same_v<T, scene::Csg>) {
          if (s.kind == scene::CsgKind::Union || s.kind == scene::CsgKind::Merge) {
            for (const auto& c : s.children) {
              Bounds cb = bounds_of(*c);
              if (cb.infinite)
                b.infinite = true;
              else if (!cb.empty())
                b.add(cb.lo), b.add(cb.hi);
            }
          } else {
            b = intersection_bounds(s);
          }
        } else if constexpr (requires(Vec3& v) { shape_box(s, v, v); }) {
          if (!shape_box(s, b.lo, b.hi)) b = infinite();
        } else if constexpr (requires { T::kName; }) {
          b.add(Vec3(0, 0, 0));  // no box written for it yet: counted as finite
        } else if constexpr (std::is_same_v<T, scene::Unsupported>) {
          // Not drawn yet. Polynomial surfaces are unbounded in POV-Ray; the rest are finite.
          if (s.what == "poly" || s.what == "cubic" || s.what == "quartic" || s.what == "quadric" ||
              s.what == "polynomial")
            b = infinite();
          else
            b.add(Vec3(0, 0, 0));
        }
      },
      o.shape);
  return b;
}

// The shape's bounds narrowed by bounded_by (which replaces them) and clipped_by (which cuts
// them down), all in object space.
Bounds object_bounds(const scene::Object& o, bool use_bound = true) {
  Bounds b = shape_bounds(o);
  auto narrow = [&](const std::vector<scene::ObjectPtr>& list, bool replace) {
    bool first = true;
    for (const auto& c : list) {
      // An inverted clip (everything outside it) bounds nothing: POV-Ray skips it, so a plane
      // clipped by an inverted box stays infinite (benchmark.pov's floor).
      if (c->inverse && !replace) continue;
      Bounds cb = bounds_of(*c);
      if (cb.infinite) continue;
      if ((replace && first) || b.infinite) {
        b = cb;
      } else {
        b.lo = math::max(b.lo, cb.lo);
        b.hi = math::min(b.hi, cb.hi);
      }
      first = false;
    }
  };
  if (use_bound) narrow(o.bounded_by, true);
  narrow(o.clipped_by, false);
  return b;
}

Bounds bounds_of(const scene::Object& o) {
  return transformed(object_bounds(o), o.transform);
}

struct Counter {
  const std::unordered_set<const scene::Object*>& unsplit;
  scene::Stats& stats;

  // moved: a split union around o was transformed. POV-Ray then recomputes each child's box
  // from its shape alone, so a child's bounded_by no longer narrows it (clipped_by still does).
  void count(const scene::Object& o, const scene::Transform& outer, bool moved = false) {
    scene::Transform t = o.transform.then(outer);
    if (const auto* c = std::get_if<scene::Csg>(&o.shape)) {
      if (c->kind == scene::CsgKind::Union && !o.inverse && !unsplit.count(&o)) {
        bool inner_moved = moved || !o.transform.is_identity();
        for (const auto& child : c->children) count(*child, t, inner_moved);
        for (const auto& l : c->lights)
          if (l->looks_like) count(*l->looks_like, t, inner_moved);
        return;
      }
    }
    // A text object is a union of its characters (POV-Ray counts each one).
    if (const auto* text = std::get_if<scene::Text>(&o.shape); text && !unsplit.count(&o)) {
      Bounds g;
      g.add({0, -0.2, std::min(0.0, text->thickness)});
      g.add({kGlyphWidth, kGlyphHeight - 0.2, std::max(0.0, text->thickness)});
      g = transformed(g, t);
      Vec3 d = g.hi - g.lo;
      int n = static_cast<int>(text->string.size());
      (d.x * d.y * d.z <= kMaxFiniteVolume ? stats.finite_objects : stats.infinite_objects) += n;
      return;
    }
    Bounds b = transformed(object_bounds(o, !moved), t);
    bool inf = b.infinite;
    if (!inf && !b.empty()) {
      Vec3 d = b.hi - b.lo;
      inf = !(d.x * d.y * d.z <= kMaxFiniteVolume);
    }
    if (inf)
      ++stats.infinite_objects;
    else
      ++stats.finite_objects;
  }
};

}  // namespace

void count_object(const scene::Object& obj, const std::unordered_set<const scene::Object*>& unsplit,
                  scene::Stats& stats) {
  Counter{unsplit, stats}.count(obj, scene::Transform());
}

bool object_extent(const scene::Object& obj, scene::Vec3& lo, scene::Vec3& hi) {
  Bounds b = bounds_of(obj);
  if (b.infinite || b.empty()) return false;
  lo = b.lo;
  hi = b.hi;
  return true;
}

scene::Light transformed(const scene::Light& l, const scene::Transform& t) {
  scene::Light r = l;
  r.location = t.point(l.location);
  r.point_at = t.point(l.point_at);
  r.axis1 = t.vector(l.axis1);
  r.axis2 = t.vector(l.axis2);
  return r;
}

void collect_lights(const scene::Object& obj, const scene::Transform& outer,
                    std::vector<scene::Light>& out) {
  const auto* c = std::get_if<scene::Csg>(&obj.shape);
  if (!c || c->light_group) return;  // a light group's lights stay with it (POV-Ray counts none)
  scene::Transform t = obj.transform.then(outer);
  for (const auto& l : c->lights) out.push_back(transformed(*l, t));
  for (const auto& child : c->children) collect_lights(*child, t, out);
}

}  // namespace strale::sdl
