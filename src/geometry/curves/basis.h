// B-spline basis functions: the Cox-de Boor recursion as written, and the efficient
// span-local triangular scheme with derivatives.
#pragma once

#include <span>

namespace strale::curves {

// N_{i,p}(u) straight from the Cox-de Boor recursion (0/0 taken as 0). Exponential in p;
// meant as the readable reference the fast scheme is tested against. The half-open support
// [u_i, u_{i+p+1}) is closed at the right end of the knot vector so the last function is 1
// at the domain end.
double cox_de_boor(std::span<const double> knots, int i, int p, double u);

// The p+1 basis functions that are non-zero on knot span `span`:
// out[r] = N_{span-p+r, p}(u), r = 0..p. Builds the triangle of degrees 0..p in place, with
// no division by zero for repeated knots.
void basis_functions(std::span<const double> knots, int span, int p, double u, double* out);

// Derivatives up to order n (n may exceed p; those rows are zero):
// ders[k * (p+1) + r] = d^k/du^k N_{span-p+r, p}(u).
void basis_derivatives(std::span<const double> knots, int span, int p, double u, int n,
                       double* ders);

// The common case n = 1, cheaper: out[r] = N_{span-p+r,p}(u) and d[r] its first derivative,
// from p (N_{i,p-1} / (u_{i+p} - u_i) - N_{i+1,p-1} / (u_{i+p+1} - u_{i+1})).
void basis_first_derivatives(std::span<const double> knots, int span, int p, double u, double* out,
                             double* d);

}  // namespace strale::curves
