// What surrounds the objects, as plain data: fog, rainbow, sky_sphere (POV-Ray 3.7), and the
// photon and subsurface settings of the scene, its objects and its lights.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "math/matrix.h"
#include "math/vec.h"
#include "scene/color.h"
#include "scene/source_location.h"

namespace strale::scene {

using math::Transform;
using math::Vec3;

struct Pigment;

// fog { }: fog_type 1 constant, 2 ground fog. POV-Ray 3.7 measured: the ground fog's density is
// 1 at heights (along up) up to fog_offset and 1 / (1 + ((h - fog_offset) / fog_alt)^2) above
// (half at fog_offset + fog_alt; the manual's squared-sum formula is not what it draws). A
// distance of 0 turns the fog off. Any other fog_type is taken as 1, as POV-Ray does.
struct Fog {
  int fog_type = 1;
  double distance = 0;
  Color color{0, 0, 0};
  Vec3 turbulence;  // zero: none
  double turb_depth = 0.5;
  int octaves = 6;
  double omega = 0.5, lambda = 2;
  double fog_offset = 0, fog_alt = 0;
  Vec3 up{0, 1, 0};  // as written, then turned by the transforms written after it
  Transform transform;
  SourceLocation where;
};

// rainbow { }: POV-Ray 3.7 takes no transforms here, and refuses arc_angle < falloff_angle.
struct Rainbow {
  Vec3 direction;
  double angle = 0, width = 0;
  double distance = 1e7;  // "a sufficiently large value" (POV-Ray: no bow on objects)
  double jitter = 0;
  Vec3 up{0, 1, 0};
  double arc_angle = 180, falloff_angle = 180;
  struct MapEntry {
    double value = 0;
    Color color;
  };
  std::vector<MapEntry> color_map;
  SourceLocation where;
};

// sky_sphere { pigment { } ... }: the pigments, the last on top, evaluated at the ray's unit
// direction turned by the inverse transform (a direction: translations do nothing, and it is not
// normalised again). emission scales the sky's own colour, not what shows through it.
struct SkySphere {
  std::vector<std::shared_ptr<const Pigment>> pigments;
  Color emission{1, 1, 1};
  Transform transform;
  SourceLocation where;
};

// global_settings { photons { } }
struct PhotonSettings {
  double spacing = 0;  // spacing or count decides how many photons are shot
  int count = 0;
  int gather_min = 20, gather_max = 100;
  int media_max_steps = 0;
  double media_factor = 1;
  double jitter = 0.4;
  std::optional<int> max_trace_level;
  std::optional<double> adc_bailout;
  double autostop = 0;
  double expand_increase = 0.2;
  int expand_min = 40;
  // radius gather, multiplier, media gather, media multiplier (0: automatic)
  double radius = 0, radius_multiplier = 1, media_radius = 0, media_radius_multiplier = 1;
  std::string load_file, save_file;
  SourceLocation where;
};

// photons { } in an object.
struct ObjectPhotons {
  bool target = false;
  double spacing_multiplier = 1;
  bool refraction = false, reflection = false;
  bool collect = true, pass_through = false;
  SourceLocation where;
};

// photons { } in a light source.
struct LightPhotons {
  bool refraction = true, reflection = true, area_light = false;
  SourceLocation where;
};

// global_settings { subsurface { samples diffuse, single  radiosity b } }
struct SubsurfaceSettings {
  int samples_diffuse = 50, samples_single = 50;
  bool radiosity = false;
  SourceLocation where;
};

}  // namespace strale::scene
