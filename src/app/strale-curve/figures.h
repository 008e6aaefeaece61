// The figures: one curve with its control polygon and knots, and the lecture notes' figures
// drawn again from the library.
#pragma once

#include <string>
#include <vector>

#include "app/strale-curve/plot.h"
#include "geometry/curves/nurbs_curve.h"

namespace strale::curve_tool {

// The curve (sampled finely), its control polygon and points, and its knots as red dots.
Figure curve_figure(const curves::NurbsCurve& c, const std::string& title);
// A control polygon and the polyline a subdivision scheme made from it.
Figure polyline_figure(const std::vector<math::Vec3>& control,
                       const std::vector<math::Vec3>& result, bool closed,
                       const std::string& title);

// Names: nurbs-weights, circle, de-casteljau, midpoint, chaikin, fourpoint, trim.
std::vector<std::string> notes_figure_names();
// Throws std::runtime_error for an unknown name.
Figure notes_figure(const std::string& name);

}  // namespace strale::curve_tool
