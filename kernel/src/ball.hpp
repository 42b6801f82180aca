#pragma once
// Midpoint-radius enclosures ("balls") for the straight-line formulas of the circle constructions
// (kernel-internal): a value m and a radius r >= 0 such that the exact result of the same formula
// on the exact inputs lies in [m - r, m + r]. An Interval operation rounds both bounds outward and
// tests for NaN and overflow at every step; a ball operation evaluates the formula once on the
// midpoints and adds a few nonnegative terms to the radius, without branches. Much less
// work, with enclosures as tight (constructions.cpp uses them where the inputs are not exact).
//
// Derivation (round to nearest, u = 2^-53). For exact values A in [a.m - a.r, a.m + a.r] and B
// likewise, and m = fl(a.m op b.m), which is within u |m| of a.m op b.m (plus 2^-1075 when m is
// subnormal):
//   A + B, A - B:  within a.r + b.r of a.m +- b.m;
//   A B:           within |a.m| b.r + a.r |b.m| + a.r b.r of a.m b.m;
//   A^2:           within (2 |a.m| + a.r) a.r of a.m^2;
//   A / B:         (|b.m| > b.r) within (a.r + |a.m / b.m| b.r) / (|b.m| - b.r) of a.m / b.m;
//   sqrt(A):       (a.m > a.r) within a.r / (sqrt(a.m - a.r) + sqrt(a.m)) of sqrt(a.m), as
//                  |sqrt(A) - sqrt(a.m)| = |A - a.m| / (sqrt(A) + sqrt(a.m)) and A >= a.m - a.r.
// The radius is those terms plus kU |m| (kU = 2u: the rounding of m, with room), the sum times
// kGrow = 1 + 2^-45 (the at most ten roundings of the radius's own arithmetic, the rounded m in
// place of a.m / b.m and sqrt(a.m), and the rounded sqrt(a.m - a.r), lose at most a relative
// 12u < 2^-48 of it), plus kEta = 2^-1070 (absolute: covers subnormal results and
// radius terms that underflow, at most 2^-1074 each, at most ten). Certified bounds, not
// tolerances.
//
// Overflow and invalid operations: an inf or NaN midpoint or radius stays inf or NaN through
// every operation except a division, which returns NaN unless its divisor is finite and surely
// nonzero; sqrt returns NaN unless its argument is surely positive. Callers test `finite()` on
// the results, and the sign tests below are false on NaN.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <arcsweep/kernel/interval.hpp>

namespace arcsweep::detail {

struct Ball {
  double m = 0, r = 0;
};

inline constexpr double kBallU = 0x1p-52;           // 2u: the rounding of one result (certified bound)
inline constexpr double kBallGrow = 1 + 0x1p-45;    // the rounding of the radius's arithmetic (certified bound)
inline constexpr double kBallEta = 0x1p-1070;       // underflow, absolute (certified bound)

[[gnu::always_inline]] inline double ball_radius(double terms, double m) {
  return (terms + kBallU * std::fabs(m)) * kBallGrow + kBallEta;
}
[[gnu::always_inline]] inline Ball ball_nan() {
  const double n = std::numeric_limits<double>::quiet_NaN();
  return {n, n};
}

/// An input double: exact.
[[gnu::always_inline]] inline Ball ball(double v) { return {v, 0}; }
/// An interval's middle and half-width (rounded up). (std::max, not fmax, which is a call: where a
/// bound is NaN or infinite, so is m, and the results are not finite.)
[[gnu::always_inline]] inline Ball ball(const Interval& i) {
  const double m = i.mid();
  return {m, std::max(i.hi() - m, m - i.lo()) * kBallGrow + kBallEta};
}

[[gnu::always_inline]] inline Ball operator+(Ball a, Ball b) {
  const double m = a.m + b.m;
  return {m, ball_radius(a.r + b.r, m)};
}
[[gnu::always_inline]] inline Ball operator-(Ball a, Ball b) {
  const double m = a.m - b.m;
  return {m, ball_radius(a.r + b.r, m)};
}
[[gnu::always_inline]] inline Ball operator-(Ball a) { return {-a.m, a.r}; }
[[gnu::always_inline]] inline Ball operator*(Ball a, Ball b) {
  const double m = a.m * b.m;
  return {m, ball_radius(std::fabs(a.m) * b.r + a.r * std::fabs(b.m) + a.r * b.r, m)};
}
[[gnu::always_inline]] inline Ball square(Ball a) {
  const double m = a.m * a.m;
  return {m, ball_radius((2 * std::fabs(a.m) + a.r) * a.r, m)};
}
[[gnu::always_inline]] inline Ball operator/(Ball a, Ball b) {
  const double am = std::fabs(b.m);
  if (!(am > b.r && am <= std::numeric_limits<double>::max())) return ball_nan();  // may be zero, or not finite
  const double m = a.m / b.m;
  return {m, ball_radius((a.r + std::fabs(m) * b.r) / (am - b.r), m)};
}
[[gnu::always_inline]] inline Ball sqrt(Ball a) {
  if (!(a.m > a.r)) return ball_nan();  // not surely positive (or NaN)
  const double m = std::sqrt(a.m);
  return {m, ball_radius(a.r / (std::sqrt(a.m - a.r) + m), m)};
}

[[gnu::always_inline]] inline bool surely_positive(Ball a) { return a.m > a.r; }
[[gnu::always_inline]] inline bool surely_negative(Ball a) { return -a.m > a.r; }
[[gnu::always_inline]] inline bool finite(Ball a) { return std::isfinite(a.m) && std::isfinite(a.r); }

/// The interval [m - r, m + r], rounded outward: fl(m -+ e) with e = r kGrow + kU |m| + kEta lies
/// outside m -+ r (its rounding error is at most u (|m| + e)).
[[gnu::always_inline]] inline Interval to_interval(Ball a) {
  const double e = a.r * kBallGrow + kBallU * std::fabs(a.m) + kBallEta;
  return Interval(a.m - e, a.m + e);
}

// One formula for both arithmetics (constructions.cpp, predicates.cpp): the same names for
// Interval, whose sign tests are its own and whose bounds stay bounds after overflow.
[[gnu::always_inline]] inline bool surely_positive(const Interval& i) { return i.lo() > 0; }
[[gnu::always_inline]] inline bool surely_negative(const Interval& i) { return i.hi() < 0; }
[[gnu::always_inline]] inline bool finite(const Interval&) { return true; }
[[gnu::always_inline]] inline const Interval& to_interval(const Interval& i) { return i; }
[[gnu::always_inline]] inline Interval twice(const Interval& i) { return Interval(2 * i.lo(), 2 * i.hi()); }  // (exact)
[[gnu::always_inline]] inline Ball twice(Ball b) { return {2 * b.m, 2 * b.r}; }
/// A double or an enclosure in arithmetic T (Interval or Ball).
template <class T>
T lift(double v) {
  if constexpr (std::is_same_v<T, Interval>) return Interval(v);
  else return ball(v);
}
template <class T>
T lift(const Interval& i) {
  if constexpr (std::is_same_v<T, Interval>) return i;
  else return ball(i);
}

}  // namespace arcsweep::detail
