// The solvers on systems with known answers: the white furnace, Jacobi's iterates, two squares.
#include <gtest/gtest.h>

#include <cmath>

#include "gi/form_factor_matrix.h"
#include "gi/solvers.h"
#include "test_models.h"

namespace strale::gi {
namespace {

constexpr double kE = 0.3, kRho = 0.6;

struct Furnace {
  Model model = test::closed_box(1, 1, 1, 0.34, {kE, kE, kE}, {kRho, kRho, kRho});
  FormFactors F;
  Furnace() {
    FormFactorOptions o;
    // Rows sum to 1 within 2e-4 and reciprocity is exact, which shooting relies on.
    o.method = FormFactorMethod::Analytic;
    F = compute_form_factors(model, o, nullptr);
  }
};

const Furnace& furnace() {
  static const Furnace f;
  return f;
}

TEST(WhiteFurnace, EverySolverGivesEOverOneMinusRho) {
  const Furnace& f = furnace();
  SolveOptions o;
  o.tolerance = 1e-7;
  o.max_iterations = 100000;
  const double exact = kE / (1 - kRho);
  for (SolverKind kind : {SolverKind::Jacobi, SolverKind::GaussSeidel, SolverKind::Shooting}) {
    const std::vector<Rgb> e = own_emission(f.model);
    const Solution s = kind == SolverKind::Jacobi        ? solve_jacobi(f.model, f.F, e, o)
                       : kind == SolverKind::GaussSeidel ? solve_gauss_seidel(f.model, f.F, e, o)
                                                         : solve_shooting(f.model, f.F, e, o);
    ASSERT_FALSE(s.residual.empty());
    EXPECT_LE(s.residual.back(), 1e-7) << solver_name(kind);
    for (const Rgb& b : s.radiosity) {
      EXPECT_NEAR(b.x, exact, exact * 1e-3) << solver_name(kind);
      EXPECT_NEAR(b.z, exact, exact * 1e-3) << solver_name(kind);
    }
  }
}

TEST(WhiteFurnace, JacobiIterateK) {
  // B_k = E sum_{m<=k} (rho F)^m 1 = e (1 - rho^(k+1)) / (1 - rho) when rows sum to 1.
  const Furnace& f = furnace();
  for (int k = 1; k <= 6; ++k) {
    SolveOptions o;
    o.tolerance = 0;
    o.max_iterations = k;
    const Solution s = solve_jacobi(f.model, f.F, own_emission(f.model), o);
    ASSERT_EQ(s.iterations, k);
    const double expect = kE * (1 - std::pow(kRho, k + 1)) / (1 - kRho);
    for (const Rgb& b : s.radiosity) EXPECT_NEAR(b.y, expect, expect * 1e-4) << k;
    // The residual of iterate k - 1 is the change it took, e rho^k, relative to e.
    EXPECT_NEAR(s.residual.back(), 3 * std::pow(kRho, k) * kE / (3 * kE), 1e-4) << k;
  }
}

TEST(WhiteFurnace, GaussSeidelNeedsFewerSweepsThanJacobi) {
  const Furnace& f = furnace();
  SolveOptions o;
  o.tolerance = 1e-6;
  const auto e = own_emission(f.model);
  const int jacobi = solve_jacobi(f.model, f.F, e, o).iterations;
  const int gs = solve_gauss_seidel(f.model, f.F, e, o).iterations;
  EXPECT_LT(gs, jacobi);
  // Jacobi's residual falls by rho per sweep: log(1e-6) / log(0.6) = 27 sweeps.
  EXPECT_NEAR(jacobi, std::ceil(std::log(1e-6) / std::log(kRho)), 1);
}

TEST(WhiteFurnace, ShootingAmbientGivesTheRightMeanEarly) {
  // After a few shots the ambient term makes up the mean of what is not yet shot: in a furnace
  // with one reflectance the area-weighted mean is exact at every step.
  const Furnace& f = furnace();
  for (int shots : {0, 5, 20}) {
    SolveOptions o;
    o.tolerance = 0;
    o.max_iterations = shots;
    const Solution s = solve_shooting(f.model, f.F, own_emission(f.model), o);
    ASSERT_EQ(s.iterations, shots);
    double num = 0, den = 0;
    for (Index i = 0; i < f.model.size(); ++i) {
      num += f.model.elements[i].area * s.radiosity[i].x;
      den += f.model.elements[i].area;
    }
    EXPECT_NEAR(num / den, kE / (1 - kRho), 1e-4 * kE / (1 - kRho)) << shots;
    // Without the ambient term the early mean is far off.
    o.ambient = false;
    if (shots == 5) {
      const Solution raw = solve_shooting(f.model, f.F, own_emission(f.model), o);
      EXPECT_LT(raw.radiosity[0].x, 0.9 * kE / (1 - kRho));
    }
  }
}

TEST(TwoSquares, ReceiverIsRhoFE) {
  // An emitter (diffuse 0) facing a receiver of reflectance rho: B = rho F E on the receiver.
  Model m;
  m.surfaces = {{1, Side::Front, ""}, {2, Side::Front, ""}};
  add_parallelogram(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 5, 5, {{2, 2, 2}, {0, 0, 0}, 0, true});
  add_parallelogram(m, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 5, 5, {{0, 0, 0}, {0.5, 0.25, 1}, 1, true});
  FormFactorOptions fo;
  fo.method = FormFactorMethod::Analytic;
  const FormFactors F = compute_form_factors(m, fo, nullptr);
  const Solution s = solve_gauss_seidel(m, F, own_emission(m), {});
  Rgb sum;
  double area = 0;
  for (Index i = 0; i < m.size(); ++i) {
    if (m.elements[i].surface != 1) continue;
    sum += s.radiosity[i] * m.elements[i].area;
    area += m.elements[i].area;
  }
  const Rgb mean = sum / area;
  EXPECT_NEAR(mean.x, 0.5 * 0.199825 * 2, 1e-5);
  EXPECT_NEAR(mean.y, 0.25 * 0.199825 * 2, 1e-5);
  EXPECT_NEAR(mean.z, 1.0 * 0.199825 * 2, 1e-5);
}

TEST(Solvers, ShootingMatchesGaussSeidelOnAnOpenScene) {
  // An open box (no lid): energy escapes, so the answer is not the furnace's.
  Model m = test::closed_box(1, 1, 1, 0.5, {0, 0, 0}, {0.7, 0.5, 0.3});
  for (Index i = 0; i < m.size(); ++i) {
    if (m.elements[i].surface == 0) m.elements[i].emission = {1, 1, 1};
    if (m.elements[i].surface == 1) m.elements[i].reflectance = {0, 0, 0};
  }
  FormFactorOptions fo;
  fo.method = FormFactorMethod::Analytic;
  const FormFactors F = compute_form_factors(m, fo, nullptr);
  SolveOptions o;
  o.tolerance = 1e-9;
  o.max_iterations = 100000;
  o.ambient = false;
  const auto gs = solve_gauss_seidel(m, F, own_emission(m), o);
  const auto sh = solve_shooting(m, F, own_emission(m), o);
  const auto ja = solve_jacobi(m, F, own_emission(m), o);
  for (Index i = 0; i < m.size(); ++i) {
    EXPECT_NEAR(sh.radiosity[i].x, gs.radiosity[i].x, 1e-7);
    EXPECT_NEAR(ja.radiosity[i].y, gs.radiosity[i].y, 1e-7);
  }
  // Each residual sequence falls.
  for (const Solution* s : {&gs, &ja})
    for (std::size_t k = 1; k < s->residual.size(); ++k)
      EXPECT_LE(s->residual[k], s->residual[k - 1]);
}

}  // namespace
}  // namespace strale::gi
