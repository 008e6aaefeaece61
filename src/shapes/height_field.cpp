#include "shapes/height_field.h"

#include <algorithm>
#include <cmath>

#include "shapes/triangle.h"

namespace strale::shapes {

namespace {

// The corners of a cell's two triangles, as offsets (dx, dz) from its (0, 0) corner: the upper
// half (x above z) is (0,0) (1,1) (1,0), the lower (0,0) (0,1) (1,1).
constexpr int kCorner[2][3][2] = {{{0, 0}, {0, 1}, {1, 1}}, {{0, 0}, {1, 1}, {1, 0}}};

// Heights as POV-Ray keeps them: 16-bit levels.
constexpr double kLevels = 65535;

// The smooth normal at a sample as POV-Ray 3.7 makes it (measured, tests/shapes/
// height_field_test.cpp): in the grid's own units (a cell is 1 wide, a height level 1 high)
// the unit normals of the six triangles around the sample are summed, the sum is made unit
// length and kept as whole multiples of 1/32767, cut toward zero. Steep walls thereby keep
// nearly vertical normals at their top and bottom (the sum of flat and wall normals points
// 45 degrees in level units, almost straight up once the levels are scaled down), and gentle
// slopes take stepped normals.
Vec3 level_normal(const HeightGrid& g, int ix, int iz) {
  // POV-Ray keeps whole levels, cut down (a function's 0.05 is level 3276): the slopes, and
  // so the cut normals, follow them. The small allowance keeps a float's 16-bit level whole.
  auto corner = [&](int x, int z) {
    return Vec3(x, std::floor(double(g.at(x, z)) * kLevels + 1e-3), z);
  };
  Vec3 sum;
  auto add = [&](int cx, int cz, int k) {
    if (cx < 0 || cz < 0 || cx >= g.nx - 1 || cz >= g.nz - 1) return;
    for (int upper = 0; upper < 2; ++upper) {
      if (k >= 0 && k != upper) continue;
      const auto& c = kCorner[upper];
      Vec3 a = corner(cx + c[0][0], cz + c[0][1]), b = corner(cx + c[1][0], cz + c[1][1]),
           d = corner(cx + c[2][0], cz + c[2][1]);
      Vec3 n = cross(b - a, d - a);
      if (n.y < 0) n = -n;
      if (length_squared(n) > 0) sum += normalize(n);
    }
  };
  add(ix - 1, iz - 1, -1);  // the sample is this cell's (1, 1) corner: both halves
  add(ix, iz, -1);          // its (0, 0) corner: both
  add(ix - 1, iz, 1);       // its (1, 0) corner: the upper half only
  add(ix, iz - 1, 0);       // its (0, 1) corner: the lower half only
  if (length_squared(sum) == 0) return {0, 1, 0};
  const Vec3 n = normalize(sum) * 32767;
  return {std::trunc(n.x), std::trunc(n.y), std::trunc(n.z)};
}

Ray nudged(const Ray& ray) {
  double scale = 1e-9 * (1 + length(ray.origin));
  return {ray.origin + Vec3(0.57, 0.13, 0.81) * scale, ray.direction};
}

}  // namespace

HeightField::HeightField(HeightGrid grid, const math::Transform& to_world, bool smooth,
                         double water_level)
    : Shape(ShapeKind::HeightField),
      grid_(std::move(grid)),
      to_world_(to_world),
      smooth_(smooth),
      water_level_(water_level) {
  const int cx = grid_.nx - 1, cz = grid_.nz - 1;
  for (int iz = 0; iz < cz; ++iz)
    for (int ix = 0; ix < cx; ++ix)
      for (bool upper : {false, true}) {
        if (!drawn(ix, iz, upper)) continue;
        ++triangles_;
        for (const auto& c : kCorner[upper]) {
          int x = ix + c[0], z = iz + c[1];
          bounds_.extend(to_world_.point(Vec3(x / double(cx), grid_.at(x, z), z / double(cz))));
        }
      }
  // Each level's block covers 2 x 2 blocks of the one below (the first, 2 x 2 cells), up to a
  // single block.
  int level = 0;
  while (blocks_x(level) > 1 || blocks_z(level) > 1) {
    const int below_x = blocks_x(level), below_z = blocks_z(level);
    Level up{(below_x + 1) / 2, (below_z + 1) / 2, {}};
    up.range.assign(size_t(up.nx) * up.nz, Range{1, -1});
    for (int bz = 0; bz < below_z; ++bz)
      for (int bx = 0; bx < below_x; ++bx) {
        const Range s = range_at(level, bx, bz);
        if (s.lo > s.hi) continue;
        Range& r = up.range[size_t(bz / 2) * up.nx + bx / 2];
        if (r.lo > r.hi) r = s;
        r.lo = std::min(r.lo, s.lo), r.hi = std::max(r.hi, s.hi);
      }
    levels_.push_back(std::move(up));
    ++level;
  }
}

std::uint64_t HeightField::memory_need(int nx, int nz) {
  std::uint64_t bytes = std::uint64_t(nx) * std::uint64_t(nz) * sizeof(float);
  std::uint64_t bx = std::uint64_t(std::max(nx - 1, 1)), bz = std::uint64_t(std::max(nz - 1, 1));
  while (bx > 1 || bz > 1) {
    bx = (bx + 1) / 2, bz = (bz + 1) / 2;
    bytes += bx * bz * sizeof(Range);
  }
  return bytes;
}

HeightField::Range HeightField::cell_range(int ix, int iz) const {
  Range r{1, -1};
  for (bool upper : {false, true}) {
    if (!drawn(ix, iz, upper)) continue;
    for (const auto& c : kCorner[upper]) {
      float h = grid_.height[size_t(iz + c[1]) * grid_.nx + ix + c[0]];
      if (r.lo > r.hi) r = {h, h};
      r.lo = std::min(r.lo, h), r.hi = std::max(r.hi, h);
    }
  }
  return r;
}

HeightField::Range HeightField::range_at(int level, int bx, int bz) const {
  if (level == 0) return cell_range(bx, bz);
  const Level& lv = levels_[level - 1];
  return lv.range[size_t(bz) * lv.nx + bx];
}

bool HeightField::drawn(int ix, int iz, bool upper) const {
  for (const auto& c : kCorner[upper])
    if (!(grid_.at(ix + c[0], iz + c[1]) < water_level_)) return true;
  return false;
}

Ray HeightField::to_grid(const Ray& world) const {
  Vec3 o = to_world_.inverse_point(world.origin), d = to_world_.inverse_vector(world.direction);
  const double sx = grid_.nx - 1, sz = grid_.nz - 1;
  return {{o.x * sx, o.y, o.z * sz}, {d.x * sx, d.y, d.z * sz}};
}

template <class F>
void HeightField::walk(const Ray& ray, double tmin, double tmax, F&& f) const {
  const Vec3 &o = ray.origin, &d = ray.direction;
  const Vec3 inv{1 / d.x, 1 / d.y, 1 / d.z};
  const int cx = grid_.nx - 1, cz = grid_.nz - 1;
  const int top_level = int(levels_.size());
  const Range all = range_at(top_level, 0, 0);
  if (all.lo > all.hi) return;
  const double pad = 1e-9 * (1 + std::fabs(all.lo) + std::fabs(all.hi));
  BBox box{{-1e-9, all.lo - pad, -1e-9}, {cx + 1e-9, all.hi + pad, cz + 1e-9}};
  double t0 = tmin, t1 = tmax;
  if (!box.intersect(o, inv, t0, t1)) return;
  struct Node {
    int level, bx, bz;
    double t0, t1;  // where the ray is over the node's cells
  };
  // Depth-first, nearer children first: at most two waiting siblings per level. The ray's
  // path over a node's cells crosses its two middle lines at most once each, so it passes
  // its children in the order of those crossings; only the heights need testing then.
  Node stack[3 * 40];
  int top = 0;
  stack[top++] = {top_level, 0, 0, t0, t1};
  while (top > 0) {
    const Node n = stack[--top];
    if (n.t0 > tmax) continue;
    const Range r = range_at(n.level, n.bx, n.bz);
    if (r.lo > r.hi) continue;
    const double b = std::min(n.t1, tmax);
    const double ya = o.y + n.t0 * d.y, yb = o.y + b * d.y;
    const double pad = 1e-9 * (1 + std::fabs(r.lo) + std::fabs(r.hi));
    if (std::min(ya, yb) > r.hi + pad || std::max(ya, yb) < r.lo - pad) continue;
    if (n.level == 0) {
      for (bool upper : {false, true}) {
        if (!drawn(n.bx, n.bz, upper)) continue;
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) {
          int ix = n.bx + kCorner[upper][k][0], iz = n.bz + kCorner[upper][k][1];
          p[k] = {double(ix), grid_.at(ix, iz), double(iz)};
        }
        double t, u, v;
        if (Triangle::hit_uv(p[0], p[1] - p[0], p[2] - p[0], ray, tmin, tmax, t, u, v))
          tmax = f(t, n.bx, n.bz, upper, u, v, tmax);
      }
      continue;
    }
    const int half = 1 << (n.level - 1);
    const int x_mid = (2 * n.bx + 1) * half, z_mid = (2 * n.bz + 1) * half;
    const bool split_x = 2 * n.bx + 1 < blocks_x(n.level - 1);
    const bool split_z = 2 * n.bz + 1 < blocks_z(n.level - 1);
    // The child the ray starts over, and where it crosses the middle lines.
    const double px = o.x + n.t0 * d.x, pz = o.z + n.t0 * d.z;
    int i = split_x && (px > x_mid || (px == x_mid && d.x > 0)) ? 1 : 0;
    int j = split_z && (pz > z_mid || (pz == z_mid && d.z > 0)) ? 1 : 0;
    double tx = split_x && d.x != 0 ? (x_mid - o.x) * inv.x : BBox::kInf;
    double tz = split_z && d.z != 0 ? (z_mid - o.z) * inv.z : BBox::kInf;
    if (!(tx > n.t0 && tx < n.t1)) tx = BBox::kInf;
    if (!(tz > n.t0 && tz < n.t1)) tz = BBox::kInf;
    Node path[3];
    int count = 0;
    double start = n.t0;
    for (int step = 0; step < 2; ++step) {
      bool x_first = tx <= tz;
      double t = x_first ? tx : tz;
      if (t == BBox::kInf) break;
      path[count++] = {n.level - 1, 2 * n.bx + i, 2 * n.bz + j, start, t};
      start = t;
      if (x_first)
        i = 1 - i, tx = BBox::kInf;
      else
        j = 1 - j, tz = BBox::kInf;
    }
    path[count++] = {n.level - 1, 2 * n.bx + i, 2 * n.bz + j, start, n.t1};
    for (int k = count - 1; k >= 0; --k) stack[top++] = path[k];
  }
}

Hit HeightField::make_hit(double t, int ix, int iz, bool upper, double u, double v) const {
  Hit h;
  h.t = t;
  h.shape = this;
  const double sx = grid_.nx - 1, sz = grid_.nz - 1;
  Vec3 local[3];
  for (int k = 0; k < 3; ++k) {
    int x = ix + kCorner[upper][k][0], z = iz + kCorner[upper][k][1];
    local[k] = {x / sx, grid_.at(x, z), z / sz};
  }
  // Made in the height field's space and turned up there, so that a mirroring transform
  // cannot turn it downwards.
  Vec3 flat = cross(local[1] - local[0], local[2] - local[0]);
  if (flat.y < 0) flat = -flat;
  flat = to_world_.normal(flat);
  h.normal = length(flat) > 0 ? normalize(flat) : Vec3(0, 1, 0);
  if (smooth_) {
    h.flat = h.normal;
    // The corners' normals taken to world space and blended there (blending in level units
    // would let a near-vertical corner's large y outweigh the others: measured).
    const double w[3] = {1 - u - v, u, v};
    Vec3 n;
    for (int k = 0; k < 3; ++k) {
      Vec3 c = level_normal(grid_, ix + kCorner[upper][k][0], iz + kCorner[upper][k][1]);
      c = to_world_.normal(Vec3(c.x * sx, c.y * kLevels, c.z * sz));
      n += (length(c) > 0 ? normalize(c) : Vec3(0, 1, 0)) * w[k];
    }
    if (length_squared(n) > 0) h.normal = normalize(n);
  }
  return h;
}

void HeightField::hits(const Ray& ray, double tmin, double tmax, bool nearest,
                       std::vector<Hit>& out) const {
  walk(to_grid(ray), tmin, tmax,
       [&](double t, int ix, int iz, bool upper, double u, double v, double limit) {
         Hit h = make_hit(t, ix, iz, upper, u, v);
         if (!nearest) {
           out.push_back(h);
           return limit;
         }
         if (out.empty())
           out.push_back(h);
         else
           out[0] = h;
         return t;
       });
}

bool HeightField::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  thread_local std::vector<Hit> one;
  one.clear();
  hits(ray, tmin, tmax, true, one);
  if (one.empty()) hits(nudged(ray), tmin, tmax, true, one);
  if (one.empty()) return false;
  hit = one[0];
  return true;
}

void HeightField::intersect_all(const Ray& ray, double tmin, std::vector<Hit>& out) const {
  size_t before = out.size();
  hits(ray, tmin, BBox::kInf, false, out);
  if (out.size() == before) hits(nudged(ray), tmin, BBox::kInf, false, out);
}

double HeightField::surface_height(double x, double z) const {
  double fx = std::clamp(x, 0.0, 1.0) * (grid_.nx - 1);
  double fz = std::clamp(z, 0.0, 1.0) * (grid_.nz - 1);
  int ix = std::min(int(fx), grid_.nx - 2), iz = std::min(int(fz), grid_.nz - 2);
  double u = fx - ix, v = fz - iz;
  double h00 = grid_.at(ix, iz), h10 = grid_.at(ix + 1, iz);
  double h01 = grid_.at(ix, iz + 1), h11 = grid_.at(ix + 1, iz + 1);
  if (u >= v) return h00 + u * (h10 - h00) + v * (h11 - h10);
  return h00 + v * (h01 - h00) + u * (h11 - h01);
}

bool HeightField::contains(const Vec3& p) const {
  Vec3 q = to_world_.inverse_point(p);
  if (!(q.x >= 0 && q.x <= 1 && q.z >= 0 && q.z <= 1)) return false;
  return q.y < surface_height(q.x, q.z);
}

}  // namespace strale::shapes
