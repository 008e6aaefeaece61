#include "osd_oracle.h"

#include <algorithm>
#include <string>

namespace strale::mesh::test {

OsdResult osd_refine(const Mesh& m, const SubdivisionOptions& o, int levels) {
  Far::TopologyDescriptor desc;
  std::vector<int> sizes, verts;
  for (Index f = 0; f < m.num_faces(); ++f) {
    sizes.push_back(int(m.face_size(f)));
    for (Index v : m.face_vertices(f)) verts.push_back(int(v));
  }
  std::vector<int> crease_pairs, corners;
  std::vector<float> crease_weights, corner_weights;
  for (Index e = 0; e < m.num_edges(); ++e)
    if (m.edge_sharpness(e) > 0) {
      crease_pairs.push_back(int(m.edge_vertex(e, 0)));
      crease_pairs.push_back(int(m.edge_vertex(e, 1)));
      crease_weights.push_back(m.edge_sharpness(e));
    }
  for (Index v = 0; v < m.num_vertices(); ++v)
    if (m.vertex_sharpness(v) > 0) {
      corners.push_back(int(v));
      corner_weights.push_back(m.vertex_sharpness(v));
    }
  desc.numVertices = int(m.num_vertices());
  desc.numFaces = int(m.num_faces());
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = verts.data();
  desc.numCreases = int(crease_weights.size());
  desc.creaseVertexIndexPairs = crease_pairs.data();
  desc.creaseWeights = crease_weights.data();
  desc.numCorners = int(corners.size());
  desc.cornerVertexIndices = corners.data();
  desc.cornerWeights = corner_weights.data();

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(o.boundary == BoundaryRule::EdgeAndCorner
                                      ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                      : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  sdc.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
  const auto type =
      o.scheme == Scheme::Loop ? OpenSubdiv::Sdc::SCHEME_LOOP : OpenSubdiv::Sdc::SCHEME_CATMARK;
  OsdResult r;
  r.refiner.reset(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
      desc, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(type, sdc)));
  Far::TopologyRefiner::UniformOptions uo(levels);
  uo.fullTopologyInLastLevel = true;
  r.refiner->RefineUniform(uo);

  r.levels.resize(levels + 1);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.position(v);
    r.levels[0].push_back({p.x, p.y, p.z});
  }
  Far::PrimvarRefinerReal<double> primvar(*r.refiner);
  for (int l = 1; l <= levels; ++l) {
    r.levels[l].resize(r.refiner->GetLevel(l).GetNumVertices());
    OsdPoint* dst = r.levels[l].data();
    primvar.Interpolate(l, r.levels[l - 1].data(), dst);
  }
  return r;
}

void osd_limit(const OsdResult& r, std::vector<Vec3>& pos, std::vector<Vec3>& tan1,
               std::vector<Vec3>& tan2) {
  const auto& last = r.levels.back();
  std::vector<OsdPoint> p(last.size()), t1(last.size()), t2(last.size());
  Far::PrimvarRefinerReal<double> primvar(*r.refiner);
  OsdPoint* pp = p.data();
  OsdPoint* pt1 = t1.data();
  OsdPoint* pt2 = t2.data();
  primvar.Limit(last.data(), pp, pt1, pt2);
  pos.clear();
  tan1.clear();
  tan2.clear();
  for (std::size_t i = 0; i < last.size(); ++i) {
    pos.push_back(p[i].vec());
    tan1.push_back(t1[i].vec());
    tan2.push_back(t2[i].vec());
  }
}

namespace {
// True if b is a cyclic rotation of a.
bool same_cycle(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t s = 0; s < a.size(); ++s) {
    bool ok = true;
    for (std::size_t i = 0; i < a.size() && ok; ++i) ok = a[i] == b[(i + s) % b.size()];
    if (ok) return true;
  }
  return false;
}
}  // namespace

bool match_levels(const OsdResult& r, const std::vector<Mesh>& ours, SubdivisionOptions o,
                  std::vector<std::vector<Index>>& vmap, std::string& message) {
  const int levels = int(ours.size()) - 1;
  vmap.assign(levels + 1, {});
  std::vector<std::vector<int>> fmap(levels + 1);
  for (Index v = 0; v < ours[0].num_vertices(); ++v) vmap[0].push_back(v);
  for (Index f = 0; f < ours[0].num_faces(); ++f) fmap[0].push_back(int(f));
  for (int l = 0; l < levels; ++l) {
    const Mesh& p = ours[l];
    const Mesh& c = ours[l + 1];
    const auto& pl = r.refiner->GetLevel(l);
    const auto& cl = r.refiner->GetLevel(l + 1);
    if (int(c.num_vertices()) != cl.GetNumVertices() || int(c.num_faces()) != cl.GetNumFaces() ||
        int(c.num_edges()) != cl.GetNumEdges()) {
      message = "level " + std::to_string(l + 1) + ": counts differ";
      return false;
    }
    auto& vm = vmap[l + 1];
    vm.assign(c.num_vertices(), kNone);
    const Index nv = Index(p.num_vertices()), ne = Index(p.num_edges());
    for (Index v = 0; v < nv; ++v) vm[v] = Index(pl.GetVertexChildVertex(int(vmap[l][v])));
    for (Index e = 0; e < ne; ++e) {
      const int oe =
          pl.FindEdge(int(vmap[l][p.edge_vertex(e, 0)]), int(vmap[l][p.edge_vertex(e, 1)]));
      if (oe < 0) {
        message = "edge not found";
        return false;
      }
      vm[nv + e] = Index(pl.GetEdgeChildVertex(oe));
    }
    if (o.scheme == Scheme::CatmullClark)
      for (Index f = 0; f < p.num_faces(); ++f)
        vm[nv + ne + f] = Index(pl.GetFaceChildVertex(fmap[l][f]));
    // Faces: find each child face among the OpenSubdiv children of its parent's match.
    auto& fm = fmap[l + 1];
    fm.assign(c.num_faces(), -1);
    for (Index f = 0; f < c.num_faces(); ++f) {
      const Index parent = o.scheme == Scheme::CatmullClark ? p.face_of(f) : f / 4;
      std::vector<int> mine;
      for (Index v : c.face_vertices(f)) mine.push_back(int(vm[v]));
      auto kids = pl.GetFaceChildFaces(fmap[l][parent]);
      for (int k = 0; k < kids.size(); ++k) {
        auto fv = cl.GetFaceVertices(kids[k]);
        std::vector<int> theirs(fv.begin(), fv.end());
        if (same_cycle(mine, theirs)) fm[f] = kids[k];
      }
      if (fm[f] < 0) {
        message = "level " + std::to_string(l + 1) + ": face " + std::to_string(f) +
                  " has no counterpart with the same vertex cycle";
        return false;
      }
    }
  }
  return true;
}

}  // namespace strale::mesh::test
