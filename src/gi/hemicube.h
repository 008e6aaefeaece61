// The hemicube (Cohen and Greenberg 1985), as the notes present form factors: a half cube over a
// point of the receiving element, every element projected onto its five faces with a depth
// buffer, and each pixel's precomputed delta form factor added to the element it shows.
//
// Its known faults, kept on purpose: it measures from one point (the element's centre), so an
// element next to a large close neighbour gets a point-to-area factor where an area-to-area one
// is meant (the "point-to-area trap": wrong for elements close compared to their size); and
// elements smaller than a pixel alias (some get nothing, some a whole pixel). Both shrink as the
// resolution grows and the elements stay well apart.
#pragma once

#include <vector>

#include "gi/model.h"

namespace strale::gi {

class Hemicube {
 public:
  // `resolution` pixels across the top face; the side faces are half as tall.
  explicit Hemicube(int resolution);

  // Adds F(from the point `at` with unit normal `n` -> element j) into row[j] for every element
  // the hemicube sees (row has model.size() entries); `self` and elements facing away from the
  // point are skipped. Returns the sum of the
  // delta form factors of pixels that see nothing (the fraction leaving the scene).
  double row(const Model& model, const Vec3& at, const Vec3& n, long self,
             std::vector<double>& row);

  // The sum of all delta form factors (1 up to the discretisation).
  double total() const;
  int resolution() const { return res_; }

 private:
  int res_;
  std::vector<double> top_delta_, side_delta_;  // res x res and res x res/2
  std::vector<float> depth_;
  std::vector<int> item_;
};

}  // namespace strale::gi
