#include "geometry/mesh/subdivide.h"

#include <stdexcept>

#include "geometry/mesh/refine.h"

namespace strale::mesh {

Mesh subdivide_once(const Mesh& mesh, const SubdivisionOptions& options) {
  return options.scheme == Scheme::Loop ? detail::loop_step(mesh, options.boundary)
                                        : detail::catmull_clark_step(mesh, options.boundary);
}

Mesh subdivide(const Mesh& mesh, const SubdivisionOptions& options, int levels) {
  if (levels < 0) throw std::invalid_argument("subdivision levels must be >= 0");
  if (levels == 0) return mesh;
  Mesh m = subdivide_once(mesh, options);
  for (int i = 1; i < levels; ++i) m = subdivide_once(m, options);
  return m;
}

Scheme parse_scheme(const std::string& name) {
  if (name == "catmull-clark" || name == "cc" || name == "catmull_clark")
    return Scheme::CatmullClark;
  if (name == "loop") return Scheme::Loop;
  throw std::invalid_argument("unknown subdivision scheme '" + name +
                              "' (expected catmull-clark or loop)");
}

}  // namespace strale::mesh
