#pragma once
// One-root numbers a + b*sqrt(c) with rational a, b, c (c >= 0): the coordinates of intersection
// points of circles with lines and with circles. Comparison is exact.
#include <string>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/rational.hpp>

namespace arcsweep {

class OneRoot {
 public:
  OneRoot() = default;
  OneRoot(Rational a) : a_(std::move(a)) {}  // NOLINT: a rational is a one-root number
  /// a + b*sqrt(c). pre: c >= 0. Normalised: when b*sqrt(c) is rational it is folded into a.
  OneRoot(Rational a, Rational b, Rational c);

  const Rational& a() const { return a_; }
  const Rational& b() const { return b_; }  ///< 0 when the number is rational
  const Rational& c() const { return c_; }  ///< 0 when the number is rational
  bool is_rational() const { return sgn(b_) == 0; }

  /// Certified enclosure.
  Interval approx() const;
  double to_double() const { return approx().mid(); }
  std::string to_string() const;

 private:
  Rational a_, b_, c_;
};

/// Exact sign of a + b*sqrt(c), c >= 0.
Sign sign_one_root(const Rational& a, const Rational& b, const Rational& c);
/// Exact sign of p + q*sqrt(c1) + r*sqrt(c2), c1, c2 >= 0.
Sign sign_two_roots(const Rational& p, const Rational& q, const Rational& c1, const Rational& r,
                    const Rational& c2);

Sign sign(const OneRoot& x);
/// Exact comparison; the two numbers may have different roots.
Comparison compare(const OneRoot& x, const OneRoot& y);

}  // namespace arcsweep
