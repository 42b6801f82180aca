#pragma once
// The crossing of two lines through double points, enclosed by one evaluation in a binary floating
// type T and a forward error bound (kernel-internal). constructions.cpp uses it in double for the
// first enclosure of a crossing; tighter.cpp in x87 long double for the second filter stage.
//
// The crossing X = a + L (b - a), L = N / D, N = (c - a) x (d - c), D = (b - a) x (d - c), of the
// lines through a, b and c, d, evaluated once in T, with a forward error bound instead of
// interval arithmetic (less work, and a tighter enclosure). u = 2^-53; every
// operation is fl(s) = s (1 + e), |e| <= u, because the guards below keep every nonzero
// intermediate within 2^-900 .. 2^700 (no underflow, no overflow).
//  * A difference ux = fl(bx - ax) is within 1.01u |ux| of the exact one (zero exactly when the
//    exact one is). d = fl(D) is within Ed = 5u (|t1| + |t2|) of D for its two rounded products t
//    (kCrossBound, cross_bound.hpp), and n likewise within En of N.
//  * |d| > 2 Ed: D has d's sign and |D| >= |d| - Ed. Then |n/d - N/D| <= (|n/d| Ed + En) / (|d| - Ed),
//    and l = fl(n/d) is within 1.01u |l| of n/d: |l - L| <= El.
//  * x = fl(ax + fl(l ux)) is within 1.01u |x| + 1.01u |l ux| + El |ux| + (|l| + El) 1.01u |ux| of X.
//    The bound used, Ex, has 3u |x| instead of 1.01u |x| and a factor 1 + 2^-40 on the whole: that
//    covers the rounding of the bound's own arithmetic and of x - Ex and x + Ex, so the interval
//    [fl(x - Ex), fl(x + Ex)] contains X.
// Exact cases stay exact: ux == 0 means X = ax; En == 0 (both products of N zero, so N = 0) means
// X = a. False when a guard fails or the sign of D is not certain: the interval code decides then.
#include <cmath>
#include <limits>

#include <arcsweep/kernel/point.hpp>

#include <arcsweep/kernel/cross_bound.hpp>

namespace arcsweep::detail {

// The same derivation holds in any binary precision T with unit roundoff u (half its machine epsilon): double
// for the first enclosure; x87 long double (u = 2^-64, 2^11 times smaller) for the second
// stage (tighter_crossing). Bounds [x0, x1] x [y0, y1] in T.
template <class T>
bool crossing_bounds(Point a, Point b, Point c, Point d, T* x0, T* x1, T* y0, T* y1) {
  // Certified error bound, not a tolerance: u is T's unit roundoff (the derivation above). kMax
  // and kMin are range guards that keep every intermediate far from overflow and underflow, where
  // the derivation holds; outside them the interval code decides.
  constexpr T u = kUnitRoundoff<T>;  // certified: T's unit roundoff (cross_bound.hpp)
  constexpr T kMax = 0x1p200, kMin = 0x1p-200;             // range guards of the derivation, not tolerances
  const auto small = [&](double v) { return std::fabs(v) <= kMax; };  // false for NaN too
  if (!(small(a.x) && small(a.y) && small(b.x) && small(b.y) && small(c.x) && small(c.y) && small(d.x) && small(d.y)))
    return false;
  const T ux = T(b.x) - T(a.x), uy = T(b.y) - T(a.y), vx = T(d.x) - T(c.x), vy = T(d.y) - T(c.y),
          wx = T(c.x) - T(a.x), wy = T(c.y) - T(a.y);
  const auto fine = [&](T v) { return v == 0 || std::fabs(v) >= kMin; };
  if (!(fine(ux) && fine(uy) && fine(vx) && fine(vy) && fine(wx) && fine(wy))) return false;
  const CrossBoundOf<T> dd = cross_bound<T>(a, b, c, d), nn = cross_bound<T>(a, c, c, d);
  const T den = dd.d, num = nn.d, ed = dd.err, en = nn.err;
  if (!(std::fabs(den) > 2 * ed)) return false;
  if (en == 0) {  // N = 0 exactly: the crossing is a
    *x0 = *x1 = a.x;
    *y0 = *y1 = a.y;
    return true;
  }
  const T l = num / den, al = std::fabs(l);
  if (l != 0 && (al < kMin || al > kMax)) return false;
  const T el = (al * (1 + 2 * u) * ed + en) / (std::fabs(den) - ed) + 2 * u * al;
  const auto coordinate = [&](double a0, T du, T* lo, T* hi) {
    if (du == 0) {  // the line through a, b has this coordinate exactly
      *lo = *hi = a0;
      return;
    }
    const T p = l * du, v = T(a0) + p, adu = std::fabs(du);
    // Ex of the derivation above; the factor 1 + 2^-40 is part of the certified bound (it covers
    // the rounding of the bound's own arithmetic), not a tolerance.
    const T e = (1 + T(0x1p-40)) * (3 * u * std::fabs(v) + 2 * u * std::fabs(p) + el * adu * (1 + 2 * u) + 2 * u * al * adu);
    *lo = v - e;
    *hi = v + e;
  };
  coordinate(a.x, ux, x0, x1);
  coordinate(a.y, uy, y0, y1);
  return true;
}

}  // namespace arcsweep::detail
