// Test scenes built directly as scene::Scene values, independent of the scene language.
#pragma once

#include <string>

#include "scene/description.h"

namespace strale::render::test {

// A perspective camera set up by POV-Ray's rules: default right <1.33,0,0>, up y, direction z;
// `angle` sets |direction| = 0.5 |right| / tan(angle / 2); look_at turns the three vectors.
scene::Camera look_at_camera(const math::Vec3& location, const math::Vec3& look_at,
                             double angle_degrees);

scene::PigmentPtr solid(double r, double g, double b, double f = 0, double t = 0);
scene::PigmentPtr checker(scene::PigmentPtr a, scene::PigmentPtr b);
scene::TexturePtr texture(scene::PigmentPtr p, const scene::Finish* finish = nullptr);
scene::ObjectPtr object(scene::Shape shape, scene::TexturePtr tex = nullptr,
                        const math::Transform& t = {});

// examples/Ex3.pov, by hand.
scene::Scene ex3();

// The POV-Ray scene text equivalent to ex3() (for rendering a reference with povray).
std::string ex3_pov();

}  // namespace strale::render::test
