// Solvers of the radiosity system B_i = E_i + rho_i sum_j F_ij B_j (per colour channel) over a
// dense form-factor matrix. Each records its residual per iteration.
//
// Residual: the area-weighted change, sum_i A_i |dB_i| (channels added), over the emitted power
// sum_i A_i |E_i|. For Jacobi the change of an iteration is exactly the residual
// E + rho F B - B of the previous iterate; for Gauss-Seidel it is the same quantity with the
// newest values; for shooting it is the unshot power left, the quantity the method drives to 0.
#pragma once

#include <string>
#include <vector>

#include "gi/form_factor_matrix.h"
#include "gi/model.h"

namespace strale::gi {

enum class SolverKind { Jacobi, GaussSeidel, Shooting, Hierarchical };
// "jacobi", "gauss-seidel", "shooting", "hierarchical"; false for anything else.
bool parse_solver(const std::string& name, SolverKind& out);
const char* solver_name(SolverKind kind);

struct SolveOptions {
  double tolerance = 1e-4;    // stop once the residual is at most this
  int max_iterations = 1000;  // sweeps (Jacobi, Gauss-Seidel) or shots (shooting)
  bool ambient = true;        // shooting: add Cohen et al.'s ambient term to the result
};

struct Solution {
  std::vector<Rgb> radiosity;    // per element
  std::vector<double> residual;  // per iteration (a shooting iteration is one shot)
  int iterations = 0;
  Rgb ambient;  // shooting: the ambient term included in `radiosity`
};

// `emission` is the element's own E plus any first shot of direct light (see direct_light.h).
Solution solve_jacobi(const Model& model, const FormFactors& F, const std::vector<Rgb>& emission,
                      const SolveOptions& options);
Solution solve_gauss_seidel(const Model& model, const FormFactors& F,
                            const std::vector<Rgb>& emission, const SolveOptions& options);
// Progressive refinement (Cohen, Chen, Wallace, Greenberg 1988): the element with the most
// unshot power shoots it to all others, F_ji = F_ij A_i / A_j. The ambient term estimates what
// is not shot yet: (unshot power / total area) / (1 - area-weighted mean reflectance).
Solution solve_shooting(const Model& model, const FormFactors& F, const std::vector<Rgb>& emission,
                        const SolveOptions& options);

// Element emissions as a vector (no direct light).
std::vector<Rgb> own_emission(const Model& model);

}  // namespace strale::gi
