// Bezier curves by de Casteljau's construction.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec3;

// The point at t by repeated linear interpolation of the control polygon.
Vec3 de_casteljau(std::span<const Vec3> points, double t);

// Every level of the construction: level 0 is the control polygon, the last level holds the
// single point P(t). (The notes' a, b, c / d, e / f for a cubic at t = 0.5.)
std::vector<std::vector<Vec3>> de_casteljau_levels(std::span<const Vec3> points, double t);

// The two Bezier curves for [0, t] and [t, 1], read off the construction's edges.
std::pair<std::vector<Vec3>, std::vector<Vec3>> bezier_subdivide(std::span<const Vec3> points,
                                                                 double t);

}  // namespace strale::curves
