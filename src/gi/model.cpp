#include "gi/model.h"

namespace strale::gi {

bool Model::add_element(std::initializer_list<Index> corner_ids, const Rgb& emission,
                        const Rgb& reflectance, Index surface, bool occludes) {
  return add_element(corner_ids.begin(), int(corner_ids.size()), emission, reflectance, surface,
                     occludes);
}

bool Model::add_element(const Index* corner_ids, int count, const Rgb& emission,
                        const Rgb& reflectance, Index surface, bool occludes) {
  if (count < 3 || count > Poly::kMax) return false;
  Poly p;
  for (int k = 0; k < count; ++k) p.push(vertices[corner_ids[k]]);
  const double a = area(p);
  if (!(a > 0)) return false;
  Element e;
  e.first = Index(corners.size());
  e.count = Index(count);
  e.normal = unit_normal(p);
  e.center = centroid(p);
  e.area = a;
  e.emission = emission;
  e.reflectance = reflectance;
  e.surface = surface;
  e.occludes = occludes;
  corners.insert(corners.end(), corner_ids, corner_ids + count);
  elements.push_back(e);
  return true;
}

}  // namespace strale::gi
