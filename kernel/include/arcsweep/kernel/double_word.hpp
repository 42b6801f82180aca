#pragma once
// Double-word numbers with a certified error bound: a value hi + lo (normalised: hi is lo + hi
// rounded to nearest; about 106 bits) and an upper bound `err` on its distance from the exact
// number it stands for. A cheap stage before multiple-precision arithmetic for sums that need more
// than a double but rarely more than a double word (areas, docs/arrangement.md "Areas").
//
// Every bound is certified (proven), so this is a certified filter stage:
// - The addition and the multiplication are Algorithms 6 (AccurateDWPlusDW) and 12 (DWTimesDW3)
//   of Joldes, Muller and Popescu, "Tight and rigorous error bounds for basic building blocks of
//   double-word arithmetic" (ACM TOMS 44(2), 2017), whose relative errors are proven below
//   3u^2 + 13u^3 and 4u^2 (u = 2^-53, no underflow); kRel = 2^-100 is above both.
// - The division and the square root bound their rounding from the remainder of their first
//   digit (x - q0 y, x - q0^2), computed by the operations above: no further assumption.
// - Errors of the operands are carried through by first-order-exact formulas (for a product,
//   |x| ey + |y| ex + ex ey).
// - Each bound is computed in doubles rounded to nearest, then enlarged by the factor kGrow =
//   1 + 2^-48 (more than the dozen roundings of its own formula can lose) and by kAbs = 2^-1000
//   (more than underflow can add to one operation, a few units of 2^-1074).
// A value or bound that is not finite (overflow; a divisor or radicand whose sign the bounds do not
// settle) makes ok() false: the caller must use another stage.
#include <cmath>
#include <limits>

namespace arcsweep::dw {

struct Num {
  double hi = 0, lo = 0, err = 0;
};

namespace detail {
constexpr double kRel = 0x1p-100;     // certified: > the proven relative errors of + and * (see the top)
constexpr double kGrow = 1 + 0x1p-48;  // certified: covers the roundings of a bound's own formula
constexpr double kAbs = 0x1p-1000;     // certified: covers what underflow can add to one operation
constexpr double kDown = 1 - 0x1p-50;  // certified: keeps a lower bound computed to nearest below

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}
inline void fast_two_sum(double a, double b, double& s, double& e) {  // pre: |a| >= |b| or a == 0
  s = a + b;
  e = b - (s - a);
}
inline double mag(const Num& a) { return std::fabs(a.hi) + std::fabs(a.lo); }
inline double bound(double carried, double rounding) { return (carried + rounding) * kGrow + kAbs; }
inline Num failed() { return {0, 0, std::numeric_limits<double>::infinity()}; }
}  // namespace detail

/// A double, exactly.
inline Num exact(double a) { return {a, 0, 0}; }
/// a - b exactly (a double word holds the difference of two doubles).
inline Num diff(double a, double b) {
  Num z;
  detail::two_sum(a, -b, z.hi, z.lo);
  return z;
}
/// Whether the value and its bound are finite (see the top of the file).
inline bool ok(const Num& a) { return std::isfinite(a.hi) && std::isfinite(a.lo) && std::isfinite(a.err); }

inline Num operator-(const Num& a) { return {-a.hi, -a.lo, a.err}; }

inline Num operator+(const Num& x, const Num& y) {
  using namespace detail;
  double sh, sl, th, tl, vh, vl;
  two_sum(x.hi, y.hi, sh, sl);
  two_sum(x.lo, y.lo, th, tl);
  fast_two_sum(sh, sl + th, vh, vl);
  Num z;
  fast_two_sum(vh, tl + vl, z.hi, z.lo);
  z.err = bound(x.err + y.err, kRel * std::fabs(z.hi));
  return z;
}
inline Num operator-(const Num& x, const Num& y) { return x + (-y); }

inline Num operator*(const Num& x, const Num& y) {
  using namespace detail;
  const double ch = x.hi * y.hi;
  const double cl1 = std::fma(x.hi, y.hi, -ch);
  const double tl0 = x.lo * y.lo;
  const double tl1 = std::fma(x.hi, y.lo, tl0);
  const double cl2 = std::fma(x.lo, y.hi, tl1);
  Num z;
  fast_two_sum(ch, cl1 + cl2, z.hi, z.lo);
  z.err = bound(x.err * mag(y) + y.err * mag(x) + x.err * y.err, kRel * std::fabs(z.hi));
  return z;
}

/// Multiplication by 2^e, |e| < 63 (exact but for underflow and overflow).
inline Num scaled(const Num& x, int e) {
  if (x.hi == 0 && x.err == 0) return x;  // exactly zero
  const double f = e >= 0 ? static_cast<double>(1ull << e) : 1 / static_cast<double>(1ull << -e);  // 2^e exactly
  return {x.hi * f, x.lo * f, x.err * f * detail::kGrow + detail::kAbs};
}

inline Num operator/(const Num& x, const Num& y) {
  using namespace detail;
  // q = q0 + q1: q0 = x.hi / y.hi, q1 = r.hi / y.hi for the remainder r of X - q0 Y, where X, Y
  // are the values held. With R = X - q0 Y exactly (|R - r| <= r.err) and |Y| >= ylow:
  // |X / Y - q| = |R / Y - q1| <= (r.err + |r.lo|) / |Y| + |r.hi| |y.lo| / (|Y| |y.hi|) + u |q1|.
  const double q0 = x.hi / y.hi;
  const Num r = Num{x.hi, x.lo, 0} - Num{y.hi, y.lo, 0} * exact(q0);
  const double q1 = r.hi / y.hi;
  Num q;
  two_sum(q0, q1, q.hi, q.lo);
  const double ylow = (std::fabs(y.hi) - std::fabs(y.lo)) * kDown;  // <= |Y|
  const double yexact = (ylow - y.err * kGrow) * kDown;               // <= |the exact divisor|
  if (!(yexact > 0)) return failed();
  constexpr double u = 0x1p-53;  // certified: the relative error of one rounding to nearest
  const double rounding =
      ((r.err + std::fabs(r.lo)) / ylow + std::fabs(r.hi) * (std::fabs(y.lo) / ylow / std::fabs(y.hi)) + u * std::fabs(q1)) * kGrow;
  // The operands' errors: |x'/y' - X/Y| <= (ex + |X/Y| ey) / |y'|.
  q.err = bound((x.err + (mag(q) + rounding) * y.err) / yexact, rounding);
  return q;
}

/// The square root. pre: the exact number x stands for is >= 0.
inline Num sqrt(const Num& x) {
  using namespace detail;
  if (x.hi == 0 && x.err == 0) return exact(0);
  // For exact numbers y', y >= 0, |sqrt(y') - sqrt(y)| <= sqrt(|y' - y|): the bound near 0.
  const double near_zero = std::sqrt(x.err) * kGrow;
  if (!(x.hi > 0)) return {0, 0, near_zero + kAbs};  // the exact number is in [0, x.err]
  // q = q0 + q1: q0 = sqrt(x.hi), q1 = r.hi / (2 q0) for the remainder r of X - q0^2, X the value
  // held. With R = X - q0^2 exactly (|R - r| <= r.err), sqrt(X) - q0 = R / (sqrt(X) + q0), and
  // |1 / (sqrt(X) + q0) - 1 / (2 q0)| = |R| / ((sqrt(X) + q0)^2 2 q0) <= |R| / (2 q0^3):
  // |sqrt(X) - q| <= (r.err + |r.lo|) / q0 + |r.hi| |R| / (2 q0^3) + u |q1|.
  const double q0 = std::sqrt(x.hi);
  const Num r = Num{x.hi, x.lo, 0} - exact(q0) * exact(q0);
  const double q1 = r.hi / (2 * q0);
  Num q;
  two_sum(q0, q1, q.hi, q.lo);
  const double big_r = std::fabs(r.hi) + std::fabs(r.lo) + r.err;  // >= |R| (to nearest: kGrow)
  constexpr double u = 0x1p-53;  // certified: the relative error of one rounding to nearest
  const double rounding =
      ((r.err + std::fabs(r.lo)) / q0 + std::fabs(r.hi) * (big_r / (2 * q0) / q0 / q0) + u * std::fabs(q1)) * kGrow;
  // The operand's error: |sqrt(x') - sqrt(X)| <= ex / sqrt(X), sqrt(X) >= q - rounding.
  const double root_low = ((std::fabs(q.hi) - std::fabs(q.lo)) * kDown - rounding) * kDown;
  const double carried = root_low > 0 ? std::fmin(x.err / root_low, near_zero) : near_zero;
  q.err = bound(carried, rounding);
  return q;
}

// Constructions on double words, every coordinate relative to an origin o (a double point): near a
// far-away region the differences keep their bits.

/// The crossing of the line through a and b with the line through c and d, minus o: a + t (b - a),
/// t = ((c - a) x (d - c)) / ((b - a) x (d - c)). false for parallel lines (a divisor not bounded
/// away from 0) or a bound not finite.
inline bool crossing(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy,
                     double ox, double oy, Num* x, Num* y) {
  const Num ux = diff(bx, ax), uy = diff(by, ay), vx = diff(dx, cx), vy = diff(dy, cy);
  const Num t = (diff(cx, ax) * vy - diff(cy, ay) * vx) / (ux * vy - uy * vx);
  *x = diff(ax, ox) + t * ux;
  *y = diff(ay, oy) + t * uy;
  return ok(*x) && ok(*y);
}

/// The y of the line through a and b (a.x != b.x) at x, minus o.y, for x given minus o.x.
inline Num line_at_x(double ax, double ay, double bx, double by, double ox, double oy, const Num& x) {
  return diff(ay, oy) + (x - diff(ax, ox)) * diff(by, ay) / diff(bx, ax);
}

/// The y of the upper (sign +1) or lower (-1) half of a circle (centre c and r2 minus o) at x minus
/// o.x: cy +- sqrt(r2 - (x - cx)^2). pre: x is within the circle's x-range.
inline Num circle_at_x(const Num& cx, const Num& cy, const Num& r2, int sign, const Num& x) {
  const Num d = x - cx;
  const Num h = sqrt(r2 - d * d);
  return sign > 0 ? cy + h : cy - h;
}

}  // namespace arcsweep::dw
