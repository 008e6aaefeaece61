#include "geometry/mesh/primitives.h"

#include <algorithm>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace strale::mesh {

namespace {
constexpr double kPi = std::numbers::pi;

// Scales the vertices to circumradius r (the platonic solids are built on unit spheres).
std::vector<Vec3> scaled(std::vector<Vec3> p, double r) {
  for (Vec3& v : p) v = math::normalize(v) * r;
  return p;
}

void check_resolution(int n, int minimum, const char* what) {
  if (n < minimum)
    throw std::invalid_argument(std::string(what) + " needs a resolution of at least " +
                                std::to_string(minimum));
}
}  // namespace

Mesh make_cube() {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back({(i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5});
  // Counter-clockwise seen from outside.
  return Mesh::from_faces(
      std::move(p),
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}});
}

Mesh make_tetrahedron() {
  std::vector<Vec3> p = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  return Mesh::from_faces(scaled(p, 0.5), {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

Mesh make_octahedron() {
  std::vector<Vec3> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  return Mesh::from_faces(
      scaled(p, 0.5),
      {{0, 2, 4}, {4, 2, 1}, {1, 2, 5}, {5, 2, 0}, {4, 3, 0}, {1, 3, 4}, {5, 3, 1}, {0, 3, 5}});
}

Mesh make_icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  return Mesh::from_faces(
      scaled(p, 0.5),
      {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
       {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}});
}

Mesh make_grid(int nu, int nv) {
  check_resolution(nu, 1, "grid");
  check_resolution(nv, 1, "grid");
  std::vector<Vec3> p;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) p.push_back({-0.5 + double(i) / nu, 0.0, -0.5 + double(j) / nv});
  std::vector<Index> sizes(std::size_t(nu) * nv, 4), verts;
  auto id = [&](int i, int j) { return Index(j * (nu + 1) + i); };
  // Seen from +y, x to the right and z down the page: (i,j),(i,j+1),(i+1,j+1),(i+1,j) is
  // counter-clockwise about +y.
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      verts.insert(verts.end(), {id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
  return Mesh::from_faces(std::move(p), sizes, verts);
}

Mesh make_cylinder(int segments) {
  check_resolution(segments, 3, "cylinder");
  std::vector<Vec3> p;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * kPi * i / segments;
      p.push_back({0.5 * std::cos(a), k ? 0.5 : -0.5, -0.5 * std::sin(a)});
    }
  std::vector<std::vector<Index>> faces;
  const Index n = Index(segments);
  for (Index i = 0; i < n; ++i) faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  std::vector<Index> top, bottom;
  for (Index i = 0; i < n; ++i) {
    top.push_back(n + i);
    bottom.push_back(n - 1 - i);
  }
  faces.push_back(top);
  faces.push_back(bottom);
  return Mesh::from_faces(std::move(p), faces);
}

Mesh make_sphere(int segments, int rings) {
  check_resolution(segments, 3, "sphere");
  check_resolution(rings, 2, "sphere");
  std::vector<Vec3> p;
  p.push_back({0, -0.5, 0});
  for (int j = 1; j < rings; ++j) {
    const double phi = kPi * j / rings - kPi / 2;
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * kPi * i / segments;
      p.push_back({0.5 * std::cos(phi) * std::cos(a), 0.5 * std::sin(phi),
                   -0.5 * std::cos(phi) * std::sin(a)});
    }
  }
  const Index top = Index(p.size());
  p.push_back({0, 0.5, 0});
  const Index n = Index(segments);
  auto id = [&](int j, Index i) { return 1 + Index(j - 1) * n + i % n; };
  std::vector<std::vector<Index>> faces;
  for (Index i = 0; i < n; ++i) faces.push_back({0, id(1, i + 1), id(1, i)});
  for (int j = 1; j + 1 < rings; ++j)
    for (Index i = 0; i < n; ++i)
      faces.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1), id(j + 1, i)});
  for (Index i = 0; i < n; ++i) faces.push_back({top, id(rings - 1, i), id(rings - 1, i + 1)});
  return Mesh::from_faces(std::move(p), faces);
}

Mesh make_torus(int nu, int nv, double major, double minor) {
  check_resolution(nu, 3, "torus");
  check_resolution(nv, 3, "torus");
  std::vector<Vec3> p;
  p.reserve(std::size_t(nu) * nv);
  for (int i = 0; i < nu; ++i) {
    const double a = 2 * kPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double b = 2 * kPi * j / nv;
      const double r = major + minor * std::cos(b);
      p.push_back({r * std::cos(a), minor * std::sin(b), -r * std::sin(a)});
    }
  }
  auto id = [&](int i, int j) { return Index((i % nu) * nv + (j % nv)); };
  std::vector<Index> sizes(std::size_t(nu) * nv, 4), verts;
  verts.reserve(4 * sizes.size());
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      verts.insert(verts.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return Mesh::from_faces(std::move(p), sizes, verts);
}

bool is_primitive_name(const std::string& spec) {
  const std::string name = spec.substr(0, spec.find(':'));
  for (const char* n :
       {"cube", "tetrahedron", "octahedron", "icosahedron", "grid", "cylinder", "sphere", "torus"})
    if (name == n) return true;
  return false;
}

Mesh make_primitive(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  int a = 0, b = 0;
  if (colon != std::string::npos) {
    const std::string res = spec.substr(colon + 1);
    const auto x = res.find('x');
    try {
      std::size_t used = 0;
      a = std::stoi(res.substr(0, x), &used);
      if (used != res.substr(0, x).size()) throw std::invalid_argument("");
      if (x != std::string::npos) {
        b = std::stoi(res.substr(x + 1), &used);
        if (used != res.size() - x - 1) throw std::invalid_argument("");
      }
    } catch (const std::exception&) {
      throw std::invalid_argument("bad resolution in '" + spec + "' (expected e.g. " + name +
                                  ":16x8)");
    }
    // Written numbers are taken as written: grid:0x0 or grid:-3x2 is a mistake, not a default.
    if (a < 1 || (x != std::string::npos && b < 1))
      throw std::invalid_argument("bad resolution in '" + spec +
                                  "': the numbers must be whole and at least 1");
    // Beyond this the mesh cannot be held (about 100 bytes a face): refused before any work.
    constexpr long long kMaxFaces = 1ll << 26;
    if ((long long)a * std::max(b, 1) > kMaxFaces)
      throw std::invalid_argument("resolution in '" + spec + "' is too large (at most " +
                                  std::to_string(kMaxFaces) + " faces)");
  }
  auto or_default = [](int v, int d) { return v > 0 ? v : d; };
  if (name == "cube") return make_cube();
  if (name == "tetrahedron") return make_tetrahedron();
  if (name == "octahedron") return make_octahedron();
  if (name == "icosahedron") return make_icosahedron();
  if (name == "grid") return make_grid(or_default(a, 4), or_default(b, or_default(a, 4)));
  if (name == "cylinder") return make_cylinder(or_default(a, 16));
  if (name == "sphere") return make_sphere(or_default(a, 16), or_default(b, 8));
  if (name == "torus") return make_torus(or_default(a, 32), or_default(b, 16));
  throw std::invalid_argument("unknown primitive '" + name + "'");
}

}  // namespace strale::mesh
