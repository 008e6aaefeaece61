// The renderer's side of scene::PigmentQueries. The scene language keeps no pattern mathematics
// of its own (docs/architecture.md: sdl never links shading), so it asks here, as trace() asks
// geometry_queries.cpp. A pigment function is a shading::Pigment; a pattern function is the
// pattern's value at the pattern-space point, after its turbulence and through its wave.
#include "render/pigment_functions.h"

#include "shading/density_file.h"
#include "shading/image_map.h"
#include "shading/pattern.h"
#include "shading/pigment.h"

namespace strale::render {

namespace {

using scene::PatternKind;

shading::PigmentContext context(int noise_generator) {
  shading::PigmentContext c;
  c.noise_generator = noise_generator;
  return c;
}

class PigmentFunction : public functions::ExternalFunction {
 public:
  PigmentFunction(scene::PigmentPtr p, int noise_generator)
      : source_(std::move(p)), pigment_(source_.get(), {}, context(noise_generator)) {}
  void evaluate(const double* a, double* out) const override {
    scene::Color c = pigment_.evaluate({a[0], a[1], a[2]});
    out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.f, out[4] = c.t;
  }
  int arity() const override { return 3; }
  int components() const override { return 5; }

 private:
  scene::PigmentPtr source_;  // the compiled pigment points into it
  shading::Pigment pigment_;
};

class PatternFunction : public functions::ExternalFunction {
 public:
  PatternFunction(scene::PigmentPtr p, int noise_generator) : source_(std::move(p)) {
    const scene::Pigment& s = *source_;
    wave_ = s.wave.value_or(shading::default_wave(s.pattern));
    warps_ = shading::PatternWarps(s, !shading::takes_own_turbulence(s.pattern));
    noise_ = shading::NoiseSettings::of(s, noise_generator);
    frequency_ = s.frequency, phase_ = s.phase;
    if (s.pattern == PatternKind::PigmentPattern && s.params.pigment)
      inner_ = std::make_unique<shading::Pigment>(s.params.pigment.get(), math::Transform{},
                                                  context(noise_generator));
    if (s.pattern == PatternKind::ImagePattern && s.params.image)
      image_ = shading::ImageTexture::load(*s.params.image, std::nullopt);
    if (s.pattern == PatternKind::DensityFile && !s.params.file.empty())
      density_ = shading::DensityFile::load(s.params.file, s.where.str());
  }
  void evaluate(const double* a, double* out) const override {
    const scene::Pigment& s = *source_;
    math::Vec3 p = s.transform.inverse_point({a[0], a[1], a[2]});
    if (!warps_.empty()) p = warps_.apply(p);
    out[0] = value(s, p);
  }
  int arity() const override { return 3; }
  int components() const override { return 1; }

 private:
  double value(const scene::Pigment& s, const math::Vec3& p) const {
    // List patterns give their entry number (checker 0 or 1, hexagon 0..2), as POV-Ray's do.
    if (s.pattern == PatternKind::Checker) return shading::checker_value(p);
    if (shading::list_entry_count(s.pattern) > 0)
      return shading::list_pattern_index(s.pattern, p, s.params);
    double raw = 0.5;
    switch (s.pattern) {
      case PatternKind::PigmentPattern:
        raw = inner_ ? shading::grey_value(inner_->evaluate(p)) : 0;
        break;
      case PatternKind::DensityFile:
        raw = density_ ? density_->value(p, s.params.interpolate) : 0;
        break;
      case PatternKind::ImagePattern:
        raw = image_ ? shading::image_pattern_value(*image_, *s.params.image, p) : 0;
        break;
      default:
        raw = shading::is_noise_pattern(s.pattern)
                  ? shading::noise_pattern_value(s.pattern, s.params, noise_, p)
                  : shading::pattern_value(s.pattern, s.params, p);  // 0.5 where not drawn yet
        break;
    }
    return shading::apply_wave(raw, frequency_, phase_, wave_, s.wave_exponent);
  }

  scene::PigmentPtr source_;
  scene::WaveType wave_;
  shading::PatternWarps warps_;
  shading::NoiseSettings noise_;
  double frequency_ = 1, phase_ = 0;
  std::unique_ptr<shading::Pigment> inner_;
  std::shared_ptr<const shading::ImageTexture> image_;
  std::shared_ptr<const shading::DensityFile> density_;
};

class Queries : public scene::PigmentQueries {
 public:
  std::shared_ptr<const functions::ExternalFunction> pattern_function(
      const scene::PigmentPtr& pattern, int noise_generator) override {
    return std::make_shared<PatternFunction>(pattern, noise_generator);
  }
  std::shared_ptr<const functions::ExternalFunction> pigment_function(
      const scene::PigmentPtr& pigment, int noise_generator) override {
    return std::make_shared<PigmentFunction>(pigment, noise_generator);
  }
};

}  // namespace

std::shared_ptr<scene::PigmentQueries> make_pigment_queries() {
  return std::make_shared<Queries>();
}

}  // namespace strale::render
