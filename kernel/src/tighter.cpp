// The second filter stage for crossings of lines (RootPoint::Recipe::tighter): the crossing's
// forward error bound evaluated in x87 long double. In its own translation unit, so that the first
// stage's code (constructions.cpp) is compiled exactly as without it.
#include "tighter.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "crossing_bounds.hpp"

namespace arcsweep::detail {

namespace {
// Whether long double arithmetic runs at its declared precision right now: the x87 precision
// control can round it to double, and emulators (valgrind) compute it in double. The bound assumes
// the declared precision, so it is checked on every use (volatile: at run time, not folded by the
// compiler).
bool long_double_precise() {
  constexpr int p = std::numeric_limits<long double>::digits;
  if constexpr (p < 60) {
    return false;  // no more precise than double here: nothing to gain
  } else {
    volatile long double one = 1, tiny = std::ldexp(1.0L, -(p - 4));
    const long double s = one + tiny;
    volatile long double sq = s * s;
    return sq - one == 2 * tiny;  // (1 + t)^2 - 1 = 2t + t^2, rounded to 2t at precision p, 0 at 53
  }
}
}  // namespace

std::optional<Sign> orientation_box(Point a, Point b, const RootPoint::TightBox& c) {
  if (!long_double_precise()) return std::nullopt;
  // (b - a) x (q - a) is linear in q, so over the box its sign is the sign shared by the corners,
  // if they share one. Each corner is exact in long double; cross_bound's bound holds for its
  // evaluation there.
  // Certified error bound, not a tolerance: u is long double's unit roundoff, 5u (|t1| + |t2|)
  // cross_bound's bound; below 2^-960 (products that may have underflowed) nothing is claimed.
  constexpr long double u = std::numeric_limits<long double>::epsilon() / 2;
  std::optional<Sign> s;
  for (const long double qx : {c.x0, c.x1})
    for (const long double qy : {c.y0, c.y1}) {
      const long double t1 = (static_cast<long double>(b.x) - a.x) * (qy - a.y);
      const long double t2 = (static_cast<long double>(b.y) - a.y) * (qx - a.x);
      const long double sum = std::fabs(t1) + std::fabs(t2), d = t1 - t2, err = 5 * u * sum;
      if (!(sum >= 0x1p-960L) || !std::isfinite(sum)) return std::nullopt;
      const Sign corner = d > err ? Sign::Positive : (-d > err ? Sign::Negative : Sign::Zero);
      if (corner == Sign::Zero || (s && *s != corner)) return std::nullopt;
      s = corner;
    }
  return s;
}

bool tighter_crossing(Point a, Point b, Point c, Point d, RootPoint::TightBox* box) {
  return long_double_precise() && crossing_bounds<long double>(a, b, c, d, &box->x0, &box->x1, &box->y0, &box->y1);
}

}  // namespace arcsweep::detail
