// POV-Ray's light sources as the first shot of the radiosity solution: the light each element's
// centre receives directly, with visibility, as POV-Ray's diffuse term gives it (colour x cos,
// no 1/r^2 unless fade_distance and fade_power ask for POV-Ray's fade). An area light is its grid
// of points: the shadow is the fraction of points seen; with area_illumination the lighting is
// their mean too. The reflected part rho x H enters the system as emission.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gi/model.h"
#include "gi/visibility.h"
#include "scene/description.h"

namespace strale::gi {

// Irradiance-like incident light H per element (B gains rho x H).
std::vector<Rgb> direct_light(const Model& model, const std::vector<scene::Light>& lights,
                              const Visibility& visibility,
                              const std::function<void(const std::string&)>& warn);

// The same at one point x with unit normal n (lifted off its surface by the caller); `extent`
// bounds the scene (parallel lights' shadow rays go that far).
Rgb direct_light_at(const Vec3& x, const Vec3& n, const std::vector<scene::Light>& lights,
                    const Visibility& visibility, double extent);

// POV-Ray's spotlight factor for the cosine between the spot's axis and the direction to the
// point: cos^tightness, times the smooth step from falloff to radius (angles in degrees).
double spot_factor(const scene::Light& light, double cos_axis);

}  // namespace strale::gi
