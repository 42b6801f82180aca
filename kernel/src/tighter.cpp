// The long double filter stage (tighter.hpp): all the kernel's long double arithmetic, behind
// long_double_stage_available(). In its own translation unit, so that the first stage's code
// (constructions.cpp) is compiled exactly as without it.
#include "tighter.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <arcsweep/kernel/cross_bound.hpp>
#include "crossing_bounds.hpp"

namespace arcsweep::detail {

bool long_double_stage_available() {
  if constexpr (!kLongDoubleWider) {
    return false;  // no more precise than double here: nothing to gain
  } else {
    // The x87 precision control can round long double arithmetic to double, and emulators
    // (valgrind) compute it in double: checked at run time (volatile: not folded by the compiler).
    constexpr int p = std::numeric_limits<long double>::digits;
    volatile long double one = 1, tiny = std::ldexp(1.0L, -(p - 4));
    const long double s = one + tiny;
    volatile long double sq = s * s;
    return sq - one == 2 * tiny;  // (1 + t)^2 - 1 = 2t + t^2, rounded to 2t at precision p, 0 at 53
  }
}

std::optional<Sign> orientation_box(Point a, Point b, const RootPoint::TightBox& c) {
  if (!long_double_stage_available()) return std::nullopt;
  // (b - a) x (q - a) is linear in q, so over the box its sign is the sign shared by the corners,
  // if they share one. Each corner is exact in long double; kCrossBound holds for its evaluation
  // there (cross_bound.hpp).
  using T = long double;
  std::optional<Sign> s;
  for (const T qx : {c.x0, c.x1})
    for (const T qy : {c.y0, c.y1}) {
      const CrossBoundOf<T> k = cross_bound_of<T>(T(b.x) - T(a.x), T(b.y) - T(a.y), qx - T(a.x), qy - T(a.y));
      const std::optional<Sign> corner = certain_sign(k.t1, k.t2, k.d, kCrossBound<T>);
      if (!corner || (s && *s != *corner)) return std::nullopt;
      s = corner;
    }
  return s;
}

bool tighter_crossing(Point a, Point b, Point c, Point d, RootPoint::TightBox* box) {
  return long_double_stage_available() && crossing_bounds<long double>(a, b, c, d, &box->x0, &box->x1, &box->y0, &box->y1);
}

}  // namespace arcsweep::detail
