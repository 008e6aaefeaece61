// The B-spline basis against its definition and its closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/curves/basis.h"
#include "geometry/curves/error.h"
#include "geometry/curves/knots.h"

namespace sc = strale::curves;

namespace {

// Knot vectors with uniform, clamped, uneven and repeated interior knots.
std::vector<std::pair<std::vector<double>, int>> cases() {
  return {
      {sc::uniform_knots(8, 3), 3},
      {sc::clamped_knots(9, 3), 3},
      {{0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, 2},
      {{0, 0, 0, 0, 0.3, 0.35, 1.7, 2, 2, 5, 5, 5, 5}, 3},
      {{-1, -1, -1, -1, -1, 0.5, 0.5, 0.5, 2, 2, 2, 2, 2}, 4},
      {{0, 1, 2, 3, 4, 5, 6, 7}, 0},
      {{0, 0, 1, 3, 3}, 1},
  };
}

// The notes' uniform cubic B-spline basis, centred at 0.
double notes_cubic(double t) {
  const double a = std::fabs(t);
  if (a >= 2) return 0;
  if (a >= 1) return std::pow(2 - a, 3) / 6;
  const double b = 1 - a;
  return (1 + 3 * b + 3 * b * b - 3 * b * b * b) / 6;
}

}  // namespace

TEST(Basis, TriangularSchemeEqualsCoxDeBoorAndSumsToOne) {
  for (const auto& [knots, p] : cases()) {
    const int n = static_cast<int>(knots.size()) - p - 1;
    const double a = knots[p], b = knots[n];
    for (int k = 0; k <= 400; ++k) {
      const double u = a + (b - a) * k / 400.0;
      const int span = sc::find_span(knots, p, n, u);
      ASSERT_LE(knots[span], u);
      ASSERT_LT(knots[span], knots[span + 1]);
      double nb[sc::kMaxOrder];
      sc::basis_functions(knots, span, p, u, nb);
      double sum = 0;
      for (int r = 0; r <= p; ++r) {
        EXPECT_GE(nb[r], 0.0) << "u=" << u;
        EXPECT_NEAR(nb[r], sc::cox_de_boor(knots, span - p + r, p, u), 1e-13) << "u=" << u;
        sum += nb[r];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "partition of unity at u=" << u;
      // Functions outside the span's triangle vanish.
      for (int i = 0; i < n; ++i)
        if (i < span - p || i > span) {
          EXPECT_EQ(sc::cox_de_boor(knots, i, p, u), 0.0);
        }
    }
  }
}

TEST(Basis, UniformCubicIsTheNotesFormula) {
  const auto knots = sc::uniform_knots(10, 3);  // knots 0..13; N_i centred at i + 2
  for (int i = 0; i < 10; ++i)
    for (double u = 3; u <= 10; u += 0.0625)
      EXPECT_NEAR(sc::cox_de_boor(knots, i, 3, u), notes_cubic(u - (i + 2)), 1e-14);
}

TEST(Basis, DerivativesEqualFiniteDifferences) {
  for (const auto& [knots, p] : cases()) {
    const int n = static_cast<int>(knots.size()) - p - 1;
    const int order = 3;
    for (int s = p; s < n; ++s) {
      if (knots[s] == knots[s + 1]) continue;
      const double h = (knots[s + 1] - knots[s]) * 1e-4;
      for (double f : {0.2, 0.5, 0.8}) {
        const double u = knots[s] + (knots[s + 1] - knots[s]) * f;
        std::vector<double> d((order + 2) * (p + 1)), dm((order + 2) * (p + 1)),
            dp((order + 2) * (p + 1));
        sc::basis_derivatives(knots, s, p, u, order + 1, d.data());
        sc::basis_derivatives(knots, s, p, u - h, order + 1, dm.data());
        sc::basis_derivatives(knots, s, p, u + h, order + 1, dp.data());
        for (int r = 0; r <= p; ++r) {
          EXPECT_NEAR(d[r], sc::cox_de_boor(knots, s - p + r, p, u), 1e-13);
          for (int k = 1; k <= order; ++k) {
            // Central difference of the (k-1)-th derivative.
            const double fd = (dp[(k - 1) * (p + 1) + r] - dm[(k - 1) * (p + 1) + r]) / (2 * h);
            const double scale = 1 + std::fabs(d[k * (p + 1) + r]);
            EXPECT_NEAR(d[k * (p + 1) + r], fd, 1e-5 * scale) << "k=" << k << " p=" << p;
          }
          double b1[sc::kMaxOrder], d1[sc::kMaxOrder];
          sc::basis_first_derivatives(knots, s, p, u, b1, d1);
          EXPECT_NEAR(b1[r], d[r], 1e-14);
          EXPECT_NEAR(d1[r], d[(p + 1) + r], 1e-10 * (1 + std::fabs(d1[r])));
          if (p <= order) {
            EXPECT_EQ(d[(p + 1) * (p + 1) + r], 0.0);  // beyond the degree
          }
        }
      }
    }
  }
}

TEST(Knots, ValidationNamesTheProblem) {
  auto msg = [](auto f) {
    try {
      f();
    } catch (const sc::CurveError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 0, 1, 0.5, 2, 2}, 4, 2);
            }).find("non-decreasing at index 3"),
            std::string::npos);
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 0, 1, 2, 2}, 4, 2);
            }).find("knot count 5 != points + order"),
            std::string::npos);
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 1}, 2, 0);
            }).find("order 0 < 1"),
            std::string::npos);
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 0, 0, 1, 1, 1}, 2, 4);
            }).find("too few control points"),
            std::string::npos);
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 0, NAN, 1, 1}, 3, 2);
            }).find("knot 2 is not finite"),
            std::string::npos);
  EXPECT_NE(msg([] {
              sc::validate_knots(std::vector<double>{0, 0, 0, 0}, 2, 2, "u knots");
            }).find("u knots: empty parameter domain"),
            std::string::npos);
  EXPECT_EQ(msg([] { sc::validate_knots(std::vector<double>{0, 0, 1, 1}, 2, 2); }), "no error");
}
