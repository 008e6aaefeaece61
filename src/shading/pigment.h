// Pigments compiled for evaluation: a tree of patterns with world-to-pattern matrices baked in.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "math/matrix.h"
#include "scene/color.h"
#include "scene/description.h"
#include "shading/noise_patterns.h"
#include "shading/warps.h"

namespace strale::shading {

using math::Vec2;
using math::Vec3;

class DensityFile;
class ImageTexture;
struct SurfaceInfo;

// POV-Ray's checker pattern: 0 or 1 by the parity of the sum of the floored coordinates; the
// small offset keeps faces lying exactly on integer planes (such as y = 0) on one side.
int checker_value(const Vec3& p);

// What compiling a pigment needs to know about the scene.
struct PigmentContext {
  std::optional<double> working_gamma = 1.0;  // image maps are decoded to it (nullopt: off)
  int number_of_waves = 10;                   // global_settings: ripples and waves normals
  int noise_generator = 2;                    // global_settings noise_generator
  // Told about each part of a pigment that is not drawn yet ("pigment pattern 'bozo' at ...").
  std::function<void(const std::string&)> warn;
  // The object pattern's inside test: given the pattern's object, a test of pattern-space
  // points, safe to call from every render thread (the renderer builds the object once).
  // Unset: the object pattern shows its first entry.
  std::function<std::function<bool(const Vec3&)>(const std::shared_ptr<const scene::Object>&)>
      object_inside;
};

class Pigment {
 public:
  // `to_world`: the pattern space's parent (the object's texture space) to world.
  Pigment(const scene::Pigment* source, const math::Transform& to_world,
          const PigmentContext& context = {});
  ~Pigment();

  // Colour with filter and transmit at a world point whose surface uv is `uv` (used only by
  // uv-mapped pigments; see needs_uv()). `surface`: the hit's normal and ray, for the slope and
  // aoi patterns (without it they show 0).
  scene::Color evaluate(const Vec3& world, const Vec2& uv = {},
                        const SurfaceInfo* surface = nullptr) const;
  // False when no point of the pigment has filter or transmit (shadow rays then need no colour).
  bool may_be_transparent() const;
  // True when some part of the pigment is uv-mapped, so the caller must work out the hit's uv.
  bool needs_uv() const { return needs_uv_; }
  bool is_solid() const { return kind_ == scene::PatternKind::Solid; }
  const scene::Color& solid_color() const { return color_; }

 private:
  // `point`: world, or (u, v, 0) below a uv-mapped pigment.
  scene::Color eval(const Vec3& point, const Vec2& uv) const;

  // A continuous pattern's value through its wave, then its colour or pigment map.
  scene::Color eval_map(const Vec3& p, const Vec3& at, const Vec2& uv) const;
  void compile_pattern(const scene::Pigment& source, const PigmentContext& context);

  scene::PatternKind kind_ = scene::PatternKind::Solid;
  scene::Color color_{0, 0, 0};
  bool drawn_ = true;  // false: a pattern Strale cannot draw yet shows its map at 0.5
  scene::PatternParams params_;
  std::vector<scene::ColorMapEntry> color_map_;
  std::vector<double> map_values_;  // pigment_map entries (entries_ holds their pigments)
  double frequency_ = 1, phase_ = 0, wave_exponent_ = 1;
  scene::WaveType wave_ = scene::WaveType::Ramp;
  // The warps and the turbulence modifier move the pattern-space point; noise patterns read
  // their generator and turbulence settings.
  PatternWarps warps_;
  NoiseSettings noise_;
  math::Transform to_world_;  // pattern space -> world (or -> uv space when uv-mapped)
  bool identity_ = true;
  bool uv_root_ = false;  // uv_mapping starts here: the point becomes (u, v, 0)
  bool needs_uv_ = false;
  std::vector<std::unique_ptr<Pigment>> entries_;
  std::unique_ptr<Pigment> inner_;  // pigment_pattern's pigment
  std::shared_ptr<const scene::ImageMap> image_map_;
  std::shared_ptr<const ImageTexture> image_;   // image_map's, or image_pattern's
  std::shared_ptr<const DensityFile> density_;  // density_file's voxels
  std::function<bool(const Vec3&)> inside_;     // the object pattern's object
};

}  // namespace strale::shading
