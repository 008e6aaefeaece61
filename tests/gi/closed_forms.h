// Howell's catalogue of configuration factors, written out for the tests.
#pragma once

#include <cmath>
#include <numbers>

namespace strale::gi::test {

// Directly opposed identical rectangles a x b at distance c (Howell C-11).
inline double opposed_rectangles(double a, double b, double c) {
  const double X = a / c, Y = b / c, pi = std::numbers::pi;
  return 2 / (pi * X * Y) *
         (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
          X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
          Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) -
          Y * std::atan(Y));
}

// Perpendicular rectangles sharing an edge of length l; from the one of width w to the one of
// height h (Howell C-14).
inline double perpendicular_rectangles(double l, double w, double h) {
  const double W = w / l, H = h / l, pi = std::numbers::pi;
  const double W2 = W * W, H2 = H * H;
  const double a = (1 + W2) * (1 + H2) / (1 + W2 + H2);
  const double b = std::pow(W2 * (1 + W2 + H2) / ((1 + W2) * (W2 + H2)), W2);
  const double c = std::pow(H2 * (1 + H2 + W2) / ((1 + H2) * (H2 + W2)), H2);
  return 1 / (pi * W) *
         (W * std::atan(1 / W) + H * std::atan(1 / H) -
          std::sqrt(H2 + W2) * std::atan(1 / std::sqrt(H2 + W2)) + 0.25 * std::log(a * b * c));
}

// Parallel rectangles in any position (Gross, Spindler, Hahne 1981): rectangle 1 spans
// [x1, x2] x [y1, y2], rectangle 2 [u1, u2] x [v1, v2] at distance z.
inline double parallel_rectangles(double x1, double x2, double y1, double y2, double u1, double u2,
                                  double v1, double v2, double z) {
  auto G = [z](double x, double y) {
    const double a = std::sqrt(x * x + z * z), b = std::sqrt(y * y + z * z);
    double s = 0;
    if (a > 0) s += y * a * std::atan(y / a);
    if (b > 0) s += x * b * std::atan(x / b);
    return 0.5 * (s - z * z / 2 * std::log(x * x + y * y + z * z));
  };
  const double xs[2] = {x1, x2}, ys[2] = {y1, y2}, us[2] = {u1, u2}, vs[2] = {v1, v2};
  double sum = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
          sum += ((i + j + k + l) % 2 ? -1 : 1) * G(xs[i] - us[k], ys[j] - vs[l]);
  return sum / (std::numbers::pi * (x2 - x1) * (y2 - y1));
}

// A differential area at the corner of an a x b rectangle in a parallel plane at distance c,
// facing it (Howell B-3).
inline double point_to_corner_rectangle(double a, double b, double c) {
  const double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * std::numbers::pi);
}

}  // namespace strale::gi::test
