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

// fog { }: fog_type 1 constant, 2 ground fog (densest below fog_offset, thinning over fog_alt).
struct Fog {
  int fog_type = 1;
  double distance = 0;
  Color color{0, 0, 0};
  Vec3 turbulence;  // zero: none
  double turb_depth = 0.5;
  int octaves = 6;
  double omega = 0.5, lambda = 2;
  double fog_offset = 0, fog_alt = 0;
  Vec3 up{0, 1, 0};
  Transform transform;
  SourceLocation where;
};

struct Rainbow {
  Vec3 direction;
  double angle = 0, width = 0, distance = 0;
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

// sky_sphere { pigment { } ... }: the pigments, layered in order, seen at the ray's direction.
struct SkySphere {
  std::vector<std::shared_ptr<const Pigment>> pigments;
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
  double radius = 0;  // 0: automatic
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

// global_settings { subsurface { } }
struct SubsurfaceSettings {
  int samples_diffuse = 50, samples_single = 50;
  bool radiosity = false;
};

}  // namespace strale::scene
