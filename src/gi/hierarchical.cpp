#include "gi/hierarchical.h"

#include <algorithm>
#include <cmath>

#include "gi/form_factor.h"
#include "gi/form_factor_matrix.h"
#include "gi/patch_grid.h"

namespace strale::gi {

namespace {

struct Link {
  Index from;  // the piece this one gathers from
  float f;     // F(this -> from) times visibility
};

struct Node {
  Poly poly;
  Vec3 normal, center;
  double area = 0;
  Rgb own, direct;            // the surface's E, the incident direct light
  Rgb emission, reflectance;  // E + rho x direct, and rho
  Rgb b, gathered, irradiance;
  Rgb leaf_irradiance;  // leaves: all gathered irradiance, down the tree
  Index patch = 0;
  Index first_child = 0, children = 0;
  std::vector<Link> links;
};

double max3(const Rgb& c) {
  return std::max({c.x, c.y, c.z});
}

class Hierarchy {
 public:
  Hierarchy(const Model& m, const Visibility& vis, const HierarchicalOptions& o)
      : model_(m), vis_(vis), opt_(o) {
    nodes_.reserve(m.size() * 4);
    for (Index e = 0; e < m.size(); ++e) {
      Node n;
      n.poly = m.polygon(e);
      const Element& el = m.elements[e];
      n.normal = el.normal;
      n.center = el.center;
      n.area = el.area;
      n.reflectance = el.reflectance;
      n.own = el.emission;
      shoot(n);
      n.b = n.emission;
      n.patch = e;
      nodes_.push_back(std::move(n));
    }
    for (const Node& n : nodes_) max_e_ = std::max(max_e_, max3(n.emission));
    if (max_e_ <= 0) max_e_ = 1;
  }

  void initial_links() {
    const Index roots = Index(model_.size());
    for (Index p = 0; p < roots; ++p)
      for (Index q = 0; q < roots; ++q)
        if (p != q && facing(model_, p, q)) refine(p, q);
  }

  // Cuts the links whose transport has grown above the threshold; true when any was cut.
  bool rerefine() {
    bool any = false;
    for (Index p = 0; p < nodes_.size(); ++p) {
      std::vector<Link> keep, cut;
      for (const Link& l : nodes_[p].links) (needs_cut(p, l.from) ? cut : keep).push_back(l);
      if (cut.empty()) continue;
      any = true;
      nodes_[p].links = std::move(keep);
      for (const Link& l : cut) split(p, l.from);
    }
    return any;
  }

  // One gather and push-pull sweep; returns the area-weighted change of the leaves.
  double sweep() {
    for (Node& n : nodes_) {
      Rgb h;
      for (const Link& l : n.links) h += nodes_[l.from].b * double(l.f);
      n.irradiance = h;
      n.gathered = n.reflectance * h;
    }
    double change = 0;
    const Index roots = Index(model_.size());
    for (Index r = 0; r < roots; ++r) push_pull(r, Rgb{}, Rgb{}, change);
    return change;
  }

  void balance(double& emitted, double& absorbed) const {
    for (const Node& n : nodes_) {
      if (n.children != 0) continue;
      const Rgb e = n.own + n.direct;
      const Rgb a = (Rgb{1, 1, 1} - n.reflectance) * (n.direct + n.leaf_irradiance);
      emitted += n.area * (e.x + e.y + e.z);
      absorbed += n.area * (a.x + a.y + a.z);
    }
  }

  Model leaves(std::vector<Rgb>& b) const {
    Model out;
    out.surfaces = model_.surfaces;
    // Leaves of one surface share welded corners, as the meshing gives them.
    std::vector<std::vector<Index>> by_surface(model_.surfaces.size());
    for (Index n = 0; n < nodes_.size(); ++n)
      if (nodes_[n].children == 0)
        by_surface[model_.elements[nodes_[n].patch].surface].push_back(n);
    double extent = 0;
    for (const Vec3& v : model_.vertices) extent = std::max(extent, length(v));
    for (Index s = 0; s < by_surface.size(); ++s) {
      const Index first_vertex = Index(out.vertices.size()), first_element = Index(out.size());
      for (Index n : by_surface[s]) {
        const Node& node = nodes_[n];
        Index ids[Poly::kMax];
        for (int k = 0; k < node.poly.n; ++k) {
          ids[k] = Index(out.vertices.size());
          out.vertices.push_back(node.poly[k]);
        }
        const Element& pe = model_.elements[node.patch];
        if (out.add_element(ids, node.poly.n, node.emission, node.reflectance, s, pe.occludes))
          b.push_back(node.b);
      }
      weld(out, first_vertex, first_element, 1e-9 * std::max(1.0, extent));
    }
    return out;
  }

  std::size_t links() const {
    std::size_t k = 0;
    for (const Node& n : nodes_) k += n.links.size();
    return k;
  }
  std::size_t bytes() const {
    std::size_t s = nodes_.capacity() * sizeof(Node);
    for (const Node& n : nodes_) s += n.links.capacity() * sizeof(Link);
    return s;
  }
  std::size_t size() const { return nodes_.size(); }
  double emitted_power() const {
    double p = 0;
    for (Index r = 0; r < model_.size(); ++r) {
      const Rgb& e = nodes_[r].emission;
      p += nodes_[r].area * (e.x + e.y + e.z);
    }
    return p > 0 ? p : 1;
  }

 private:
  void shoot(Node& n) const {
    if (opt_.direct_at)
      n.direct = opt_.direct_at(n.center + n.normal * (1e-7 * (1 + std::sqrt(n.area))), n.normal);
    n.emission = n.own + n.reflectance * n.direct;
  }

  double estimate(Index p, Index q) const {
    return point_to_polygon(nodes_[p].center, nodes_[p].normal, nodes_[q].poly);
  }
  bool can_cut(Index n) const { return nodes_[n].area > opt_.min_area * 4; }
  bool needs_cut(Index p, Index q) const {
    if (!can_cut(p) && !can_cut(q)) return false;
    const double f = estimate(p, q);
    return max3(nodes_[p].reflectance * nodes_[q].b) * f > opt_.bf_epsilon * max_e_ ||
           f > 0.5;  // the point estimate is poor for pieces close compared to their size
  }

  void refine(Index p, Index q) {
    if (needs_cut(p, q)) {
      split(p, q);
      return;
    }
    link(p, q);
  }

  // Refines p <- q one level down, on the larger side that can be cut.
  void split(Index p, Index q) {
    const bool cut_p = can_cut(p) && (nodes_[p].area >= nodes_[q].area || !can_cut(q));
    if (cut_p) {
      subdivide(p);
      const Index first = nodes_[p].first_child, count = nodes_[p].children;
      for (Index c = first; c < first + count; ++c) refine(c, q);
    } else {
      subdivide(q);
      const Index first = nodes_[q].first_child, count = nodes_[q].children;
      for (Index c = first; c < first + count; ++c) refine(p, c);
    }
  }

  // The link's factor: the contour integral averaged over the receiver by Radon's 7-point rule
  // (the centre alone loses energy between close pieces).
  double link_factor(Index p, Index q) const {
    std::array<QuadraturePoint, 7 * Poly::kMax> pts;
    const int count = quadrature(nodes_[p].poly, true, pts);
    double sum = 0;
    for (int k = 0; k < count; ++k)
      sum += pts[k].w * point_to_polygon(pts[k].x, nodes_[p].normal, nodes_[q].poly);
    return sum / nodes_[p].area;
  }

  void link(Index p, Index q) {
    const double f = link_factor(p, q);
    if (f <= 0) return;
    // Visibility: rays between stratified points of the two pieces.
    const Node &np = nodes_[p], &nq = nodes_[q];
    const double lift = 1e-7 * (std::sqrt(np.area) + std::sqrt(nq.area));
    int seen = 0;
    const int rays = std::max(1, opt_.visibility_rays);
    const double seed = std::fmod(p * 0.6180339887 + q * 0.41421356, 1.0);
    for (int k = 0; k < rays; ++k) {
      const Vec3 a = sample_point(np.poly, k, rays, seed) + np.normal * lift;
      const Vec3 b = sample_point(nq.poly, (k * 3 + 1) % rays, rays, 1 - seed) + nq.normal * lift;
      seen += vis_.visible(a, b);
    }
    if (seen == 0) return;
    nodes_[p].links.push_back({q, float(f * seen / rays)});
  }

  void subdivide(Index n) {
    if (nodes_[n].children > 0) return;
    const Poly poly = nodes_[n].poly;
    std::vector<Poly> parts;
    if (poly.n == 3) {
      const Vec3 ab = (poly[0] + poly[1]) * 0.5, bc = (poly[1] + poly[2]) * 0.5,
                 ca = (poly[2] + poly[0]) * 0.5;
      parts = {Poly{poly[0], ab, ca}, Poly{ab, poly[1], bc}, Poly{ca, bc, poly[2]},
               Poly{ab, bc, ca}};
    } else if (poly.n == 4) {
      const Vec3 c = (poly[0] + poly[1] + poly[2] + poly[3]) * 0.25;
      Vec3 m[4];
      for (int k = 0; k < 4; ++k) m[k] = (poly[k] + poly[(k + 1) % 4]) * 0.5;
      for (int k = 0; k < 4; ++k) parts.push_back(Poly{poly[k], m[k], c, m[(k + 3) % 4]});
    } else {
      const Vec3 c = centroid(poly);
      for (int k = 0; k < poly.n; ++k) parts.push_back(Poly{c, poly[k], poly[(k + 1) % poly.n]});
    }
    const Index first = Index(nodes_.size());
    const Node parent = nodes_[n];  // copied: push_back may move the nodes
    const Element& pe = model_.elements[parent.patch];
    for (const Poly& part : parts) {
      Node c;
      c.poly = part;
      c.normal = parent.normal;
      c.center = centroid(part);
      c.area = area(part);
      c.reflectance = parent.reflectance;
      c.own = parent.own;
      shoot(c);
      c.b = parent.b;
      c.patch = parent.patch;
      (void)pe;
      nodes_.push_back(std::move(c));
    }
    nodes_[n].first_child = first;
    nodes_[n].children = Index(parts.size());
  }

  // Returns the node's new radiosity (area mean of its leaves).
  Rgb push_pull(Index n, const Rgb& down, const Rgb& h_down, double& change) {
    Node& node = nodes_[n];
    const Rgb here = down + node.gathered;
    const Rgb h_here = h_down + node.irradiance;
    Rgb b;
    if (node.children == 0) {
      node.leaf_irradiance = h_here;
      b = node.emission + here;
      change += node.area *
                (std::fabs(b.x - node.b.x) + std::fabs(b.y - node.b.y) + std::fabs(b.z - node.b.z));
    } else {
      const Index first = node.first_child, count = node.children;
      const double a = node.area;
      for (Index c = first; c < first + count; ++c) {
        const double ac = nodes_[c].area;
        b += push_pull(c, here, h_here, change) * (ac / a);
      }
    }
    nodes_[n].b = b;
    return b;
  }

  const Model& model_;
  const Visibility& vis_;
  const HierarchicalOptions& opt_;
  std::vector<Node> nodes_;
  double max_e_ = 0;
};

}  // namespace

HierarchicalResult solve_hierarchical(const Model& patches, const Visibility& visibility,
                                      const HierarchicalOptions& options) {
  Hierarchy h(patches, visibility, options);
  h.initial_links();
  HierarchicalResult r;
  const double power = h.emitted_power();
  for (int round = 0; round < std::max(1, options.refinements); ++round) {
    int sweeps = 0;
    while (sweeps < options.solve.max_iterations) {
      const double res = h.sweep() / power;
      r.solution.residual.push_back(res);
      ++sweeps;
      ++r.solution.iterations;
      if (res <= options.solve.tolerance) break;
    }
    if (round + 1 < options.refinements && !h.rerefine()) break;
  }
  r.leaves = h.leaves(r.solution.radiosity);
  h.balance(r.emitted, r.absorbed);
  r.links = h.links();
  r.nodes = h.size();
  r.bytes = h.bytes();
  return r;
}

}  // namespace strale::gi
