// Loop's original smooth-vertex weight, tabulated for common valences.
#pragma once

#include <array>

namespace strale::mesh {

// Weight of each of the n neighbours in Loop's smooth vertex rule:
// beta(n) = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n; beta(6) = 1/16 as in the notes.
double loop_beta(int n);

namespace detail {
class LoopWeights {
 public:
  LoopWeights() {
    for (int n = 1; n < int(table_.size()); ++n) table_[n] = loop_beta(n);
  }
  double beta(int n) const { return n < int(table_.size()) ? table_[n] : loop_beta(n); }

 private:
  std::array<double, 33> table_{};
};
}  // namespace detail

}  // namespace strale::mesh
