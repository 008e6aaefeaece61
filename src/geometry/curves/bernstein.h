// Bernstein polynomials, for evaluating Bezier segments and patches on grids.
#pragma once

namespace strale::curves {

// b[a] = B_{a,p}(t) for a = 0..p; if db is not null, db[a] = d/dt B_{a,p}(t).
// Built by the triangle B_{a,k} = (1-t) B_{a,k-1} + t B_{a-1,k-1}, no factorials.
void bernstein(int p, double t, double* b, double* db = nullptr);

}  // namespace strale::curves
