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

// u x v from the four differences as rounded in precision T (double, or long double for the
// second filter stage), each the rounded difference of two exact values: the derivation above.
template <class T>
inline CrossBoundOf<T> cross_bound_of(T ux, T uy, T vx, T vy) {
  constexpr T u = std::numeric_limits<T>::epsilon() / 2;  // certified bound, not a tolerance: T's unit roundoff
  // 5u (|t1| + |t2|) bounds the error derived above (u: the largest relative error of one operation).
  const T t1 = ux * vy, t2 = uy * vx;
  return {t1, t2, t1 - t2, 5 * u * (std::fabs(t1) + std::fabs(t2))};
}

// (b1 - a1) x (b2 - a2) of double points, in precision T.
template <class T = double>
inline CrossBoundOf<T> cross_bound(Point a1, Point b1, Point a2, Point b2) {
  return cross_bound_of<T>(T(b1.x) - T(a1.x), T(b1.y) - T(a1.y), T(b2.x) - T(a2.x), T(b2.y) - T(a2.y));
}

}  // namespace arcsweep::detail
