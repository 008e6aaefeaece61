// Hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991) with BF refinement: every input
// element (a patch) is the root of a tree of ever smaller pieces; two pieces exchange energy
// through a link at the coarsest level where the radiosity it carries, rho_p F_pq B_q, is below
// a threshold (or neither can be cut further). Solving gathers along the links and pushes the
// gathered radiosity down and pulls the area-weighted mean up the trees; refinement is redone
// with the new radiosities until no link needs cutting, so the cost grows with the links
// (roughly linear in the number of patches), not with the square of the elements.
//
// The link's form factor is Lambert's contour integral from the receiving piece's centre times
// the fraction of visibility rays that pass; reciprocity is not enforced.
#pragma once

#include <functional>
#include <vector>

#include "gi/model.h"
#include "gi/solvers.h"
#include "gi/visibility.h"

namespace strale::gi {

struct HierarchicalOptions {
  double min_area = 0.01;    // pieces this small are not cut further
  double bf_epsilon = 1e-3;  // link when rho F B is below this times the largest emission
  int visibility_rays = 4;   // per link
  int refinements = 4;       // rounds of refine-then-solve
  SolveOptions solve;        // per round: gather/push-pull sweeps until the residual is small
  // The incident direct light at a piece's centre (point, unit normal); unset: none.
  std::function<Rgb(const Vec3&, const Vec3&)> direct_at;
};

struct HierarchicalResult {
  Model leaves;       // the finest pieces as elements (surfaces as in the input), for display
  Solution solution;  // radiosity per leaf; residual per sweep over all rounds
  std::size_t links = 0, nodes = 0;
  std::size_t bytes = 0;  // memory held by the trees and links
  // Over the leaves, channels added: sum A (E + H_direct) and sum A (1 - rho) (H_direct + H).
  double emitted = 0, absorbed = 0;
};

// Every piece gets its own first shot from options.direct_at.
HierarchicalResult solve_hierarchical(const Model& patches, const Visibility& visibility,
                                      const HierarchicalOptions& options);

}  // namespace strale::gi
