#pragma once
// The static filter stage of every predicate that is the sign of a cross product of differences
// (in the public headers only because the inline orientation filter, predicates.hpp, uses it;
// not an interface): the orientation of three points, the order of two segments at a common point,
// the crossing of two lines (crossing_bounds.hpp) and the corners of a long double box (tighter.cpp).
//
// The evaluation, in a binary floating type T with unit roundoff u (half its machine epsilon:
// 2^-53 in double, 2^-64 in x87 long double; u is the name of Shewchuk's paper and of the
// derivations below): from four differences ux, uy, vx, vy, each the rounded difference of two
// exact values, t1 = fl(ux vy), t2 = fl(uy vx), d = fl(t1 - t2) and sum = fl(|t1| + |t2|).
// D is the exact cross product of the exact differences.
//
// Two bounds on |d - D| are in use, both proven for this very evaluation:
//  * kOrient2dBound, Shewchuk's ccwerrboundA: |d - D| <= (3 + 16u) u sum, the rounding of the bound
//    itself included (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
//    Geometric Predicates", 1997, section 4.3). The orientation of three points uses it.
//  * kCrossBound, 5u sum, derived here: each difference is within u of its value relatively, each
//    product of two within (1 + u)^3 - 1 < 3.02u of |t|, and the subtraction adds u |d|, so
//    |d - D| <= 4.1u (|t1| + |t2|); 5u sum covers that and the rounding of sum and of the bound.
//    The order of two segments (cross_sign), the crossing of two lines (whose forward error
//    derivation takes it as Ed) and the box corners use it.
// They are not merged into one because a filter stage decides exactly where its bound lets it:
// the looser bound in the places that use the tighter one, or the other way round, would move
// cases into or out of the exact stage (exact_fallbacks, which the tool reports, would change).
// Both are proven; a merge onto kOrient2dBound would be sound, and is a change of behaviour.
//
// Valid while nothing overflows and no product underflows by more than the bound allows:
// certain_sign() checks that (sum finite and >= 2^-960; a product that underflowed is off by at
// most 2^-1075 in double, far below either bound from there on).
#include <cmath>
#include <limits>
#include <optional>

#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/sign.hpp>

namespace arcsweep::detail {

template <class T>
struct CrossBoundOf {
  T t1, t2;  // the two rounded products
  T d;       // fl(t1 - t2)
  T err;     // |d - exact| < err (kCrossBound)
};
using CrossBound = CrossBoundOf<double>;

template <class T>
inline constexpr T kUnitRoundoff = std::numeric_limits<T>::epsilon() / 2;  // certified: T's unit roundoff
/// Shewchuk's ccwerrboundA (proven bound, see above), times sum.
template <class T>
inline constexpr T kOrient2dBound = (3 + 16 * kUnitRoundoff<T>) * kUnitRoundoff<T>;
/// 5u (proven bound, derivation above), times sum.
template <class T>
inline constexpr T kCrossBound = 5 * kUnitRoundoff<T>;

// u x v from the four rounded differences, in precision T, with kCrossBound's err.
template <class T>
inline CrossBoundOf<T> cross_bound_of(T ux, T uy, T vx, T vy) {
  const T t1 = ux * vy, t2 = uy * vx;
  return {t1, t2, t1 - t2, kCrossBound<T> * (std::fabs(t1) + std::fabs(t2))};
}

// (b1 - a1) x (b2 - a2) of double points, in precision T.
template <class T = double>
inline CrossBoundOf<T> cross_bound(Point a1, Point b1, Point a2, Point b2) {
  return cross_bound_of<T>(T(b1.x) - T(a1.x), T(b1.y) - T(a1.y), T(b2.x) - T(a2.x), T(b2.y) - T(a2.y));
}

/// The sign of D when d is farther from zero than coefficient * sum (coefficient: kOrient2dBound or
/// kCrossBound), within the range where the bounds hold; nullopt otherwise.
template <class T>
inline std::optional<Sign> certain_sign(T t1, T t2, T d, T coefficient) {
  const T sum = std::fabs(t1) + std::fabs(t2);
  // 2^-960: the range guard above (where underflow cannot matter), not a tolerance.
  if (!(sum >= T(0x1p-960)) || !std::isfinite(sum)) return std::nullopt;
  const T err = coefficient * sum;
  if (d > err) return Sign::Positive;
  if (-d > err) return Sign::Negative;
  return std::nullopt;
}

}  // namespace arcsweep::detail
