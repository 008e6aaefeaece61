#include "geometry/curves/bernstein.h"

#include "geometry/curves/error.h"

namespace strale::curves {

void bernstein(int p, double t, double* b, double* db) {
  const double s = 1 - t;
  double lower[kMaxOrder];  // degree p - 1, for the derivative
  b[0] = 1;
  for (int k = 1; k <= p; ++k) {
    if (k == p && db)
      for (int a = 0; a < p; ++a) lower[a] = b[a];
    double prev = 0;
    for (int a = 0; a < k; ++a) {
      const double cur = b[a];
      b[a] = s * cur + t * prev;
      prev = cur;
    }
    b[k] = t * prev;
  }
  if (db) {
    // d/dt B_{a,p} = p (B_{a-1,p-1} - B_{a,p-1}).
    for (int a = 0; a <= p; ++a) {
      const double left = a > 0 ? lower[a - 1] : 0, right = a < p ? lower[a] : 0;
      db[a] = p * (left - right);
    }
    if (p == 0) db[0] = 0;
  }
}

}  // namespace strale::curves
