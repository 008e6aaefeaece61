// photons { } blocks of global_settings, objects and light sources (photons.cpp).
#pragma once

#include <memory>

#include "scene/description.h"
#include "sdl/token.h"

namespace strale::sdl {

class Interpreter;

// After the keyword `photons`; each reads the braces.
std::shared_ptr<const scene::PhotonSettings> parse_global_photons(Interpreter& in, const Token& kw);
// `base`: the photon settings the object or light already has (object { Id photons { } }
// changes them), or null.
std::shared_ptr<const scene::ObjectPhotons> parse_object_photons(Interpreter& in, const Token& kw,
                                                                 const scene::ObjectPhotons* base);
std::shared_ptr<const scene::LightPhotons> parse_light_photons(Interpreter& in, const Token& kw,
                                                               const scene::LightPhotons* base);

}  // namespace strale::sdl
