// POV-Ray colours carry five channels: red, green, blue, filter, transmit.
#pragma once

namespace strale::scene {

struct Color {
  double r = 0, g = 0, b = 0, f = 0, t = 0;
  constexpr Color() = default;
  constexpr Color(double r_, double g_, double b_, double f_ = 0, double t_ = 0)
      : r(r_), g(g_), b(b_), f(f_), t(t_) {}
  constexpr bool operator==(const Color&) const = default;
};

}  // namespace strale::scene
