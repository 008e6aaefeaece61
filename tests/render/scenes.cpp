#include "scenes.h"

#include <cmath>
#include <numbers>

namespace strale::render::test {

using math::Vec3;

scene::Camera look_at_camera(const Vec3& location, const Vec3& look_at, double angle) {
  scene::Camera c;
  c.location = location;
  double right_len = length(c.right), up_len = length(c.up);
  double dir_len = 0.5 * right_len / std::tan(angle * std::numbers::pi / 360);
  Vec3 sky{0, 1, 0};
  c.direction = normalize(look_at - location) * dir_len;
  c.right = normalize(cross(sky, c.direction)) * right_len;
  c.up = normalize(cross(c.direction, c.right)) * up_len;
  c.angle = angle;
  return c;
}

scene::PigmentPtr solid(double r, double g, double b, double f, double t) {
  auto p = std::make_shared<scene::Pigment>();
  p->color = {r, g, b, f, t};
  return p;
}

scene::PigmentPtr checker(scene::PigmentPtr a, scene::PigmentPtr b) {
  auto p = std::make_shared<scene::Pigment>();
  p->pattern = scene::PatternKind::Checker;
  p->entries = {a, b};
  return p;
}

scene::TexturePtr texture(scene::PigmentPtr p, const scene::Finish* finish) {
  auto t = std::make_shared<scene::Texture>();
  t->pigment = p;
  if (finish) t->finish = std::make_shared<scene::Finish>(*finish);
  return t;
}

scene::ObjectPtr object(scene::Shape shape, scene::TexturePtr tex, const math::Transform& tr) {
  auto o = std::make_shared<scene::Object>();
  o->shape = std::move(shape);
  o->texture = tex;
  o->transform = tr;
  return o;
}

scene::Scene ex3() {
  scene::Scene s;
  s.settings.assumed_gamma = 2.2;
  s.camera = look_at_camera({1, 1, -7}, {0, 0, 0}, 56);
  scene::Light light;
  light.location = {1000, 1000, -1000};
  light.color = {1, 1, 1};
  s.lights.push_back(light);
  s.objects.push_back(object(scene::Plane{{0, 0, 1}, 6}, texture(solid(1, 1, 0))));
  s.objects.push_back(
      object(scene::Plane{{0, 1, 0}, -1.5}, texture(checker(solid(0, 1, 0), solid(1, 1, 1)))));
  s.objects.push_back(object(scene::Sphere{{0, 0, 0}, 1}, texture(solid(1, 0, 0))));
  scene::Finish gold;
  gold.ambient = {0.1, 0.1, 0.1};
  gold.diffuse = 0.1;
  gold.specular = 1;
  gold.roughness = 0.001;
  gold.reflection_min = gold.reflection_max = {0.75, 0.75, 0.75};
  gold.metallic = 1;
  s.objects.push_back(object(scene::Sphere{{2, 0, 0}, 1}, texture(solid(0.85, 0.85, 0.10), &gold)));
  return s;
}

std::string ex3_pov() {
  return R"(global_settings { assumed_gamma 2.2 }
camera { location <1, 1, -7> look_at <0, 0, 0> angle 56 }
light_source { <1000, 1000, -1000> rgb 1 }
plane { <0,0,1>, 6 pigment { color rgb <1, 1, 0> } }
plane { <0, 1, 0>, -1.5 pigment { checker rgb <0,1,0>, rgb 1 } }
sphere { <0,0,0>, 1 pigment { rgb <1,0,0> } }
sphere { <2,0,0>, 1 pigment { rgb <0.85,0.85,0.10> }
  finish { ambient .1 diffuse .1 specular 1 roughness .001 reflection .75 metallic } }
)";
}

}  // namespace strale::render::test
