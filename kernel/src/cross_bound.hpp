#pragma once
// (b1 - a1) x (b2 - a2) of double points, rounded, with a bound on its error: each difference is
// within u of its value relatively (u = 2^-53), each product of two within 3.02u |t| of the exact
// one, and the final subtraction adds u |d|, so |d - D| <= 4.1u (|t1| + |t2|) < err = 5u (|t1| + |t2|)
// (the slack also covers computing err itself). Valid while nothing overflows and no product
// underflows by more than the bound allows: the callers check that (kernel-internal header, used by
// the order of two segments at a point and by the crossing of two lines).
#include <cmath>

#include <arcsweep/kernel/point.hpp>

namespace arcsweep::detail {

struct CrossBound {
  double t1, t2;  // the two rounded products
  double d;       // fl(t1 - t2)
  double err;     // |d - exact| < err
};

inline CrossBound cross_bound(Point a1, Point b1, Point a2, Point b2) {
  const double t1 = (b1.x - a1.x) * (b2.y - a2.y), t2 = (b1.y - a1.y) * (b2.x - a2.x);
  return {t1, t2, t1 - t2, 5 * 0x1p-53 * (std::fabs(t1) + std::fabs(t2))};
}

}  // namespace arcsweep::detail
