// The one exception type of the curve library: bad input gets a message that says where.
#pragma once

#include <stdexcept>
#include <string>

namespace strale::curves {

class CurveError : public std::invalid_argument {
 public:
  explicit CurveError(const std::string& what) : std::invalid_argument(what) {}
};

// Highest order (degree + 1) the evaluators accept; GLU's own limit is 24. Scratch arrays on
// the stack are sized by it, so evaluation never allocates.
inline constexpr int kMaxOrder = 32;

}  // namespace strale::curves
