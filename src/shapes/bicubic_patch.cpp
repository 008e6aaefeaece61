#include "shapes/bicubic_patch.h"

#include <algorithm>
#include <cmath>

namespace strale::shapes {

namespace {

// Bernstein weights of degree 3 at t and their derivatives.
void bernstein(double t, double (&b)[4], double (&d)[4]) {
  double s = 1 - t;
  b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
  d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

// Most steps a side: 2^8 by 2^8 subpatches already make 131072 triangles.
constexpr int kMaxSteps = 8;

struct Builder {
  const PatchNet& net;
  const math::Transform& to_world;
  double flatness;
  MeshInput out;

  std::uint32_t vertex(double u, double v) {
    out.positions.push_back(to_world.point(patch_point(net, u, v)));
    out.normals.push_back(to_world.normal(patch_normal(net, u, v)));
    out.uvs.push_back({u, v});
    return std::uint32_t(out.positions.size() - 1);
  }

  // Whether the patch over [u0, u1] x [v0, v1] is within `flatness` of the two triangles of
  // its corners, measured at the centre and the edge midpoints.
  bool flat(double u0, double u1, double v0, double v1) const {
    if (!(flatness > 0)) return false;
    Vec3 a = patch_point(net, u0, v0), b = patch_point(net, u1, v0), c = patch_point(net, u1, v1),
         d = patch_point(net, u0, v1);
    double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    const double probes[5][2] = {{um, vm}, {um, v0}, {u1, vm}, {um, v1}, {u0, vm}};
    for (const auto& p : probes) {
      double su = (p[0] - u0) / (u1 - u0), sv = (p[1] - v0) / (v1 - v0);
      Vec3 bilinear = (a * (1 - su) + b * su) * (1 - sv) + (d * (1 - su) + c * su) * sv;
      if (length(patch_point(net, p[0], p[1]) - bilinear) > flatness) return false;
    }
    return true;
  }

  void quad(double u0, double u1, double v0, double v1) {
    std::uint32_t a = vertex(u0, v0), b = vertex(u1, v0), c = vertex(u1, v1), d = vertex(u0, v1);
    for (const auto& t : {std::array<std::uint32_t, 3>{a, b, c}, {a, c, d}}) {
      MeshTriangle tri;
      tri.v = t;
      for (int k = 0; k < 3; ++k) tri.n[k] = tri.uv[k] = std::int32_t(t[k]);
      out.triangles.push_back(tri);
    }
  }

  // Halves along u while u steps are left, then along v, as long as the piece is not flat.
  void split(double u0, double u1, double v0, double v1, int us, int vs) {
    if ((us == 0 && vs == 0) || flat(u0, u1, v0, v1)) {
      quad(u0, u1, v0, v1);
      return;
    }
    if (us >= vs) {
      double um = 0.5 * (u0 + u1);
      split(u0, um, v0, v1, us - 1, vs);
      split(um, u1, v0, v1, us - 1, vs);
    } else {
      double vm = 0.5 * (v0 + v1);
      split(u0, u1, v0, vm, us, vs - 1);
      split(u0, u1, vm, v1, us, vs - 1);
    }
  }
};

}  // namespace

Vec3 patch_point(const PatchNet& net, double u, double v, Vec3* du, Vec3* dv) {
  double bu[4], bv[4], du_w[4], dv_w[4];
  bernstein(u, bu, du_w);
  bernstein(v, bv, dv_w);
  Vec3 p, pu, pv;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3& q = net[size_t(4 * i + j)];
      p += q * (bu[j] * bv[i]);
      pu += q * (du_w[j] * bv[i]);
      pv += q * (bu[j] * dv_w[i]);
    }
  if (du) *du = pu;
  if (dv) *dv = pv;
  return p;
}

Vec3 patch_normal(const PatchNet& net, double u, double v) {
  Vec3 du, dv;
  double scale = 0;
  for (const Vec3& q : net) scale = std::max(scale, length(q - net[0]));
  for (double step : {0.0, 1e-6, 1e-4, 1e-2}) {
    double uu = std::clamp(u, step, 1 - step), vv = std::clamp(v, step, 1 - step);
    patch_point(net, uu, vv, &du, &dv);
    Vec3 n = cross(du, dv);
    if (length(n) > 1e-12 * scale * scale) return normalize(n);
  }
  return {0, 0, 0};  // a patch collapsed to a curve or a point
}

MeshInput bicubic_patch_mesh(const PatchNet& net, int u_steps, int v_steps, double flatness,
                             const math::Transform& to_world) {
  Builder b{net, to_world, flatness, {}};
  b.split(0, 1, 0, 1, std::clamp(u_steps, 0, kMaxSteps), std::clamp(v_steps, 0, kMaxSteps));
  return std::move(b.out);
}

}  // namespace strale::shapes
