#pragma once
// Certified interval arithmetic on doubles, used as the first stage of every filtered predicate.
//
// Each operation is evaluated in the default round-to-nearest mode and the result r is then widened
// outward by delta = |r| 2^-51 + 2^-1074 (see down()/up() for why that covers the rounding error).
// IEEE 754 basic operations and sqrt are correctly rounded, so the exact result of the operation on
// any reals inside the operand intervals lies inside the widened interval: a certified enclosure
// (an error bound, nothing looser). Overflow gives infinite bounds,
// invalid operations give NaN; sign() then answers "undecided" and the caller runs the exact path.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <arcsweep/kernel/sign.hpp>

namespace arcsweep {

class Interval {
 public:
  constexpr Interval() = default;
  /// The exact (degenerate) interval [v, v].
  constexpr Interval(double v) : lo_(v), hi_(v) {}  // NOLINT: a double is an exact interval
  constexpr Interval(double lo, double hi) : lo_(lo), hi_(hi) {}

  constexpr double lo() const { return lo_; }
  constexpr double hi() const { return hi_; }
  double mid() const { return lo_ + (hi_ - lo_) / 2; }
  bool is_point() const { return lo_ == hi_; }

  /// The sign of every real in the interval, if they all share one; nullopt otherwise (or on NaN).
  std::optional<Sign> sign() const {
    if (lo_ > 0) return Sign::Positive;
    if (hi_ < 0) return Sign::Negative;
    if (lo_ == 0 && hi_ == 0) return Sign::Zero;
    return std::nullopt;
  }
  /// Comparison of every pair of reals drawn from a and b, if it is the same for all pairs.
  friend std::optional<Comparison> compare(const Interval& a, const Interval& b) {
    if (a.hi_ < b.lo_) return Comparison::Smaller;
    if (a.lo_ > b.hi_) return Comparison::Larger;
    if (a.is_point() && b.is_point() && a.lo_ == b.lo_) return Comparison::Equal;
    return std::nullopt;
  }

  [[gnu::always_inline]] friend Interval operator-(const Interval& a) { return Interval(-a.hi_, -a.lo_); }
  [[gnu::always_inline]] friend Interval operator+(const Interval& a, const Interval& b) {
    if (a.is_point() && b.is_point()) {
      // Knuth's TwoSum: the rounding error of s = a + b, computed exactly. When it is zero the
      // sum is exact and stays a point (this decides many degenerate cases without GMP).
      const double s = a.lo_ + b.lo_;
      const double bb = s - a.lo_;
      const double err = (a.lo_ - (s - bb)) + (b.lo_ - bb);
      if (err == 0 && std::isfinite(s)) return Interval(s);
    }
    return widen(a.lo_ + b.lo_, a.hi_ + b.hi_);
  }
  [[gnu::always_inline]] friend Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }
  [[gnu::always_inline]] friend Interval operator*(const Interval& a, const Interval& b) {
    if (a.is_point() && b.is_point()) {  // the common case: two doubles
      const double p = a.lo_ * b.lo_;
      if (std::isnan(p)) return nan();
      if (p == 0 && (a.lo_ == 0 || b.lo_ == 0)) return Interval(0);
      return widen(p, p);
    }
    // Factors that do not contain zero (the common case for wider intervals): the extremes are two
    // of the four corner products, known from the signs (the same rounded products the general
    // case takes the least and greatest of, so the same result). No 0 x inf there, hence no NaN.
    const bool a_pos = a.lo_ > 0, a_neg = a.hi_ < 0, b_pos = b.lo_ > 0, b_neg = b.hi_ < 0;
    if ((a_pos || a_neg) && (b_pos || b_neg)) {
      if (a_pos) return b_pos ? widen(a.lo_ * b.lo_, a.hi_ * b.hi_) : widen(a.hi_ * b.lo_, a.lo_ * b.hi_);
      return b_pos ? widen(a.lo_ * b.hi_, a.hi_ * b.lo_) : widen(a.hi_ * b.hi_, a.lo_ * b.lo_);
    }
    const double p1 = a.lo_ * b.lo_, p2 = a.lo_ * b.hi_, p3 = a.hi_ * b.lo_, p4 = a.hi_ * b.hi_;
    if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return nan();
    const double lo = std::min({p1, p2, p3, p4}), hi = std::max({p1, p2, p3, p4});
    // An exact zero times any real is exactly zero (keeps "x - x" terms from widening a sum);
    // all four products zero is only necessary (they may have underflowed), so check the factor.
    if (lo == 0 && hi == 0 && ((a.lo_ == 0 && a.hi_ == 0) || (b.lo_ == 0 && b.hi_ == 0))) return Interval(0);
    return widen(lo, hi);
  }
  [[gnu::always_inline]] friend Interval operator/(const Interval& a, const Interval& b) {
    if (!(b.lo_ > 0 || b.hi_ < 0)) return nan();  // divisor may be zero: undecided
    // x / y is monotone in each argument on a divisor of one sign: each extreme is one quotient,
    // its corner chosen by the signs (a NaN one, inf / inf, makes the result undecided).
    if (b.lo_ > 0)
      return widen(a.lo_ / (a.lo_ >= 0 ? b.hi_ : b.lo_), a.hi_ / (a.hi_ >= 0 ? b.lo_ : b.hi_));
    return widen(a.hi_ / (a.hi_ >= 0 ? b.hi_ : b.lo_), a.lo_ / (a.lo_ >= 0 ? b.lo_ : b.hi_));
  }
  Interval& operator+=(const Interval& b) { return *this = *this + b; }
  Interval& operator-=(const Interval& b) { return *this = *this - b; }
  Interval& operator*=(const Interval& b) { return *this = *this * b; }

  [[gnu::always_inline]] friend Interval square(const Interval& a) {
    if (a.lo_ >= 0) return widen(a.lo_ * a.lo_, a.hi_ * a.hi_);
    if (a.hi_ <= 0) return widen(a.hi_ * a.hi_, a.lo_ * a.lo_);
    const double m = std::max(-a.lo_, a.hi_);
    return Interval(0, up(m * m));
  }
  /// Enclosure of sqrt over the non-negative part of a (a must not be wholly negative).
  friend Interval sqrt(const Interval& a) {
    if (std::isnan(a.lo_) || std::isnan(a.hi_) || a.hi_ < 0) return nan();
    const double lo = a.lo_ <= 0 ? 0.0 : down(std::sqrt(a.lo_));
    return Interval(std::max(lo, 0.0), up(std::sqrt(a.hi_)));
  }

  static Interval nan() {
    const double n = std::numeric_limits<double>::quiet_NaN();
    return Interval(n, n);
  }
  static Interval whole() {
    const double inf = std::numeric_limits<double>::infinity();
    return Interval(-inf, inf);
  }

 private:
  // Outward rounding without changing the rounding mode. r is a correctly rounded result, so the
  // exact value lies within ulp(r)/2 <= |r| 2^-53 of it (or within 2^-1075 when r is subnormal).
  // delta = |r| 2^-51 + 2^-1074 is computed exactly up to an underflow the 2^-1074 term covers, and
  // r - delta, rounded, is at most r - delta + ulp(r - delta)/2 <= r - |r| 2^-52 <= r - |r| 2^-53
  // (error bound, not an epsilon). Infinite r: an overflowed lower bound becomes DBL_MAX, the most
  // that is certain; an infinite upper bound stays infinite.
  [[gnu::always_inline]] static double down(double v) {
    if (!std::isfinite(v)) return v > 0 ? std::numeric_limits<double>::max() : v;
    return v - (std::fabs(v) * 0x1p-51 + 0x1p-1074);
  }
  [[gnu::always_inline]] static double up(double v) {
    if (!std::isfinite(v)) return v < 0 ? -std::numeric_limits<double>::max() : v;
    return v + (std::fabs(v) * 0x1p-51 + 0x1p-1074);
  }
  [[gnu::always_inline]] static Interval widen(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return nan();
    return Interval(down(lo), up(hi));
  }

  double lo_ = 0, hi_ = 0;
};

}  // namespace arcsweep
