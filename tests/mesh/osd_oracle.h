// OpenSubdiv as the oracle: refines the same control mesh and lines its vertices up with ours.
#pragma once

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <vector>

#include "geometry/mesh/subdivide.h"

namespace strale::mesh::test {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

struct OsdPoint {
  double x = 0, y = 0, z = 0;
  void Clear(void* = nullptr) { x = y = z = 0; }
  void AddWithWeight(const OsdPoint& p, double w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
  Vec3 vec() const { return {x, y, z}; }
};

struct OsdResult {
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::vector<std::vector<OsdPoint>> levels;  // positions at each level, 0 = control
};

// Refines `m` uniformly `levels` times with OpenSubdiv (uniform creasing, the given scheme
// and boundary rule), keeping the full topology of the last level for limit evaluation.
OsdResult osd_refine(const Mesh& m, const SubdivisionOptions& o, int levels);

// Limit positions and tangents of the last level.
void osd_limit(const OsdResult& r, std::vector<Vec3>& pos, std::vector<Vec3>& tan1,
               std::vector<Vec3>& tan2);

// For each of our level-`level` vertices, the OpenSubdiv vertex index, found by following
// the child-of relations from the control mesh; `ours` holds our meshes for levels 0..level.
// Also checks that every face of ours is a face of OpenSubdiv's (same cycle of vertices)
// and returns false with a message if not.
bool match_levels(const OsdResult& r, const std::vector<Mesh>& ours, SubdivisionOptions o,
                  std::vector<std::vector<Index>>& vertex_map, std::string& message);

}  // namespace strale::mesh::test
