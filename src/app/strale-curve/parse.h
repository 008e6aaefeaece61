// Parsing the tool's list arguments ("1,0;1,1;0,1" and "0,0,0,1,1"), with errors that say
// which option, which item and what was wrong.
#pragma once

#include <string>
#include <vector>

#include "math/vec.h"

namespace strale::curve_tool {

// Semicolon-separated points of 2 or 3 comma-separated numbers (z = 0 when omitted).
std::vector<math::Vec3> parse_points(const std::string& text, const std::string& option);

// Comma-separated numbers.
std::vector<double> parse_numbers(const std::string& text, const std::string& option);

}  // namespace strale::curve_tool
