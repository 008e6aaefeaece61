// POV-Ray 3.7's gamma handling. Colours are computed in the scene's working space, whose gamma
// is assumed_gamma. Output decodes from that gamma to linear and encodes with File_Gamma (sRGB
// unless given). With no assumed_gamma, POV-Ray 3.7 uses 1.0 when the scene says #version 3.7
// (or later), and otherwise turns gamma correction off: working values are written unchanged.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "scene/description.h"

namespace strale::render {

class OutputGamma {
 public:
  // working_gamma: nullopt means "gamma correction off".
  OutputGamma(std::optional<double> working_gamma, std::optional<double> file_gamma)
      : working_(working_gamma), file_(file_gamma && *file_gamma > 0 ? *file_gamma : 0) {}

  double encode(double v) const {
    if (!(v > 0)) return 0;
    if (!working_) return v > 1 ? 1 : v;
    double lin = *working_ == 1 ? v : std::pow(v, *working_);
    if (lin >= 1) return 1;
    if (file_ > 0) return std::pow(lin, 1 / file_);
    return srgb_encode(lin);
  }
  // Linear light of a working-space value (for antialiasing's comparisons).
  double to_linear(double v) const {
    if (!(v > 0)) return 0;
    if (!working_) return v;
    return *working_ == 1 ? v : std::pow(v, *working_);
  }
  // A table of a monotonic curve on [0, 1] with linear interpolation: the output encodings are
  // evaluated for millions of pixels, and the table is far below an 8- or 16-bit step off.
  class Table {
   public:
    template <class F>
    explicit Table(F f) : v_(kSize + 2) {
      for (int i = 0; i <= kSize + 1; ++i) v_[i] = f(std::min(1.0, double(i) / kSize));
    }
    double operator()(double x) const {
      if (!(x > 0)) return v_[0];
      if (x >= 1) return v_[kSize];
      double p = x * kSize;
      int i = int(p);
      double f = p - i;
      return v_[i] + (v_[i + 1] - v_[i]) * f;
    }

   private:
    static constexpr int kSize = 1 << 15;
    std::vector<double> v_;
  };

  static double srgb_encode(double lin) {
    return lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
  }

 private:
  std::optional<double> working_;
  double file_;
};

// The working gamma POV-Ray 3.7 uses for a scene (see above).
inline std::optional<double> working_gamma(const scene::Scene& s) {
  if (s.settings.assumed_gamma) return *s.settings.assumed_gamma;
  if (s.language_version >= 3.7 && s.version_set) return 1.0;
  return std::nullopt;
}

}  // namespace strale::render
