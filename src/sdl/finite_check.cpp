#include "sdl/finite_check.h"

#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "functions/program.h"

namespace strale::sdl {

namespace {

using scene::Vec2;
using scene::Vec3;

bool ok(double d) { return std::isfinite(d); }
bool ok(const Vec2& v) { return ok(v.x) && ok(v.y); }
bool ok(const Vec3& v) { return ok(v.x) && ok(v.y) && ok(v.z); }
template <class T>
bool ok(const std::vector<T>& list) {
  for (const auto& e : list)
    if (!ok(e)) return false;
  return true;
}

// The first failing (name, value) pair, or nothing.
template <class... Pairs>
std::optional<std::string> first_bad(const Pairs&... pairs) {
  std::optional<std::string> bad;
  auto check = [&](const auto& pair) {
    if (!bad && !ok(pair.second)) bad = std::string(pair.first);
  };
  (check(pairs), ...);
  return bad;
}

template <class T>
std::pair<const char*, const T&> field(const char* name, const T& value) {
  return {name, value};
}

std::optional<std::string> shape_part(const scene::Shape& shape) {
  return std::visit(
      [](const auto& s) -> std::optional<std::string> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, scene::Sphere>)
          return first_bad(field("centre", s.center), field("radius", s.radius));
        else if constexpr (std::is_same_v<T, scene::Plane>)
          return first_bad(field("normal", s.normal), field("distance", s.distance));
        else if constexpr (std::is_same_v<T, scene::Box>)
          return first_bad(field("first corner", s.corner1), field("second corner", s.corner2));
        else if constexpr (std::is_same_v<T, scene::Cylinder>)
          return first_bad(field("base", s.base), field("cap", s.cap), field("radius", s.radius));
        else if constexpr (std::is_same_v<T, scene::Cone>)
          return first_bad(field("base", s.base), field("base radius", s.base_radius),
                           field("cap", s.cap), field("cap radius", s.cap_radius));
        else if constexpr (std::is_same_v<T, scene::Disc>)
          return first_bad(field("centre", s.center), field("normal", s.normal),
                           field("radius", s.radius), field("hole radius", s.hole_radius));
        else if constexpr (std::is_same_v<T, scene::Triangle>)
          return first_bad(field("corners", s.a), field("corners", s.b), field("corners", s.c));
        else if constexpr (std::is_same_v<T, scene::SmoothTriangle>)
          return first_bad(field("corners", s.a), field("corners", s.b), field("corners", s.c),
                           field("normals", s.na), field("normals", s.nb),
                           field("normals", s.nc));
        else if constexpr (std::is_same_v<T, scene::Polygon>)
          return first_bad(field("points", s.points));
        else if constexpr (std::is_same_v<T, scene::Mesh>)
          return first_bad(field("vertices", s.vertices), field("normals", s.normals),
                           field("uv coordinates", s.uvs));
        else if constexpr (std::is_same_v<T, scene::Torus>)
          return first_bad(field("major radius", s.major), field("minor radius", s.minor));
        else if constexpr (std::is_same_v<T, scene::Lathe> || std::is_same_v<T, scene::Sor>)
          return first_bad(field("points", s.points));
        else if constexpr (std::is_same_v<T, scene::Prism>)
          return first_bad(field("heights", s.height1), field("heights", s.height2),
                           field("points", s.points));
        else if constexpr (std::is_same_v<T, scene::BicubicPatch>)
          return first_bad(field("control points", s.points));
        else if constexpr (std::is_same_v<T, scene::Blob>) {
          for (const auto& c : s.components)
            if (auto bad = first_bad(field("component centres", c.center),
                                     field("component ends", c.end),
                                     field("component radii", c.radius),
                                     field("component strengths", c.strength)))
              return bad;
          return first_bad(field("threshold", s.threshold));
        } else if constexpr (std::is_same_v<T, scene::SphereSweep>) {
          for (const auto& b : s.spheres)
            if (auto bad = first_bad(field("sphere centres", b.center),
                                     field("sphere radii", b.radius)))
              return bad;
          return std::nullopt;
        } else {
          return std::nullopt;  // the other shapes check their numbers where they read them
        }
      },
      shape);
}

}  // namespace

std::optional<std::string> non_finite_part(const scene::Object& o) {
  for (const auto* m : {&o.transform.matrix(), &o.transform.inverse_matrix()})
    for (const auto& row : m->m)
      for (double d : row)
        if (!ok(d)) return std::string("transform");
  if (auto part = shape_part(o.shape)) return *part;
  return std::nullopt;
}

std::optional<std::string> non_finite_part(const scene::Light& l) {
  const double colour[] = {l.color.r, l.color.g, l.color.b};
  for (double d : colour)
    if (!ok(d)) return std::string("colour");
  return first_bad(field("location", l.location), field("point_at", l.point_at),
                   field("radius", l.radius), field("falloff", l.falloff),
                   field("tightness", l.tightness), field("fade_distance", l.fade_distance),
                   field("fade_power", l.fade_power), field("area axes", l.axis1),
                   field("area axes", l.axis2));
}

std::optional<std::string> non_finite_part(const scene::Camera& c) {
  return first_bad(field("location", c.location), field("direction", c.direction),
                   field("up vector", c.up), field("right vector", c.right),
                   field("angle", c.angle));
}

std::optional<std::string> isosurface_non_finite(const scene::Isosurface& iso) {
  const auto& f = iso.function;
  if (!f || !f->externals.empty() || !f->callees.empty() || f->vector || f->params < 3)
    return std::nullopt;
  Vec3 lo = iso.contained_by.corner1, hi = iso.contained_by.corner2;
  if (iso.contained_by.sphere) {
    const double r = iso.contained_by.radius;
    lo = iso.contained_by.center - Vec3{r, r, r};
    hi = iso.contained_by.center + Vec3{r, r, r};
  }
  std::vector<double> scratch(f->scratch_size());
  std::vector<double> args(std::size_t(f->params), 0.0);
  constexpr int kSteps = 5;
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j)
      for (int k = 0; k < kSteps; ++k) {
        const double t[3] = {double(i) / (kSteps - 1), double(j) / (kSteps - 1),
                             double(k) / (kSteps - 1)};
        args[0] = lo.x + (hi.x - lo.x) * t[0];
        args[1] = lo.y + (hi.y - lo.y) * t[1];
        args[2] = lo.z + (hi.z - lo.z) * t[2];
        const double v = f->evaluate(args.data(), scratch.data());
        if (!std::isfinite(v)) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "gives %s at <%g, %g, %g>", std::isnan(v) ? "nan" : "inf",
                        args[0], args[1], args[2]);
          return std::string(buf);
        }
      }
  return std::nullopt;
}

}  // namespace strale::sdl
