#include "render/geometry_queries.h"

#include <limits>
#include <unordered_map>

#include "render/build.h"

namespace strale::render {

namespace {

class BuiltQueries : public scene::GeometryQueries {
 public:
  bool trace(const scene::ObjectPtr& object, const scene::Vec3& origin,
             const scene::Vec3& direction, scene::Vec3& point, scene::Vec3& normal) override {
    if (direction.x == 0 && direction.y == 0 && direction.z == 0) return false;
    math::Ray ray{origin, direction};
    shapes::Hit hit;
    if (!built(object).geometry.intersect(ray, shapes::kMinT,
                                          std::numeric_limits<double>::infinity(), hit))
      return false;
    point = ray.at(hit.t);
    normal = hit.normal;
    return true;
  }

  bool inside(const scene::ObjectPtr& object, const scene::Vec3& p) override {
    return built(object).geometry.inside(p);
  }

 private:
  struct Entry {
    scene::ObjectPtr keep;  // holds the address used as the key
    std::unique_ptr<RenderScene> scene;
  };

  const RenderScene& built(const scene::ObjectPtr& object) {
    auto it = cache_.find(object.get());
    if (it != cache_.end()) return *it->second.scene;
    scene::Scene one;
    one.objects.push_back(object);
    auto rs = build_scene(one, {});  // unsupported features are reported by the real render
    const RenderScene& ref = *rs;
    cache_[object.get()] = Entry{object, std::move(rs)};
    return ref;
  }

  std::unordered_map<const scene::Object*, Entry> cache_;
};

}  // namespace

std::shared_ptr<scene::GeometryQueries> make_geometry_queries() {
  return std::make_shared<BuiltQueries>();
}

}  // namespace strale::render
