#pragma once
// (b1 - a1) x (b2 - a2) of double points, rounded, with a bound on its error: each difference is
// within u of its value relatively (u = 2^-53 in double, 2^-64 in x87 long double: the unit
// roundoff of the precision used, which the derivation only needs to be small), each product of two within 3.02u |t| of the exact
// one, and the final subtraction adds u |d|, so |d - D| <= 4.1u (|t1| + |t2|) < err = 5u (|t1| + |t2|)
// (the slack also covers computing err itself). Valid while nothing overflows and no product
// underflows by more than the bound allows: the callers check that (kernel-internal header, used by
// the order of two segments at a point and by the crossing of two lines).
#include <cmath>
#include <limits>

#include <arcsweep/kernel/point.hpp>

namespace arcsweep::detail {

template <class T>
struct CrossBoundOf {
  T t1, t2;  // the two rounded products
  T d;       // fl(t1 - t2)
  T err;     // |d - exact| < err
};
using CrossBound = CrossBoundOf<double>;

// In precision T (double, or long double for a tighter second stage): u is T's unit roundoff.
template <class T = double>
inline CrossBoundOf<T> cross_bound(Point a1, Point b1, Point a2, Point b2) {
  // Certified error bound, not a tolerance: u is the unit roundoff of T (the largest relative
  // rounding error of one operation), and 5u (|t1| + |t2|) bounds the error derived above.
  constexpr T u = std::numeric_limits<T>::epsilon() / 2;
  const T t1 = (T(b1.x) - T(a1.x)) * (T(b2.y) - T(a2.y)), t2 = (T(b1.y) - T(a1.y)) * (T(b2.x) - T(a2.x));
  return {t1, t2, t1 - t2, 5 * u * (std::fabs(t1) + std::fabs(t2))};
}

}  // namespace arcsweep::detail
