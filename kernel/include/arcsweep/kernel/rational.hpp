#pragma once
// Exact rationals (GMP). Every finite double converts exactly.
#include <gmpxx.h>

#include <arcsweep/kernel/double_word.hpp>
#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/sign.hpp>

namespace arcsweep {

using Rational = mpq_class;

/// The exact value of a finite double.
inline Rational to_rational(double d) { return Rational(d); }

inline Sign sign(const Rational& q) { return sign_of(sgn(q)); }
inline Comparison compare(const Rational& a, const Rational& b) { return to_comparison(sign_of(cmp(a, b))); }

/// A certified enclosure of q: mpq_get_d truncates towards zero, so q lies within one ulp of it.
Interval enclose(const Rational& q);

/// q as a double word with a certified error bound (<arcsweep/kernel/double_word.hpp>); not
/// finite (dw::ok false) beyond the doubles' range.
dw::Num to_double_word(const Rational& q);

/// Whether q is the square of a rational; if so and root != nullptr, *root = sqrt(q) (>= 0).
bool is_square(const Rational& q, Rational* root = nullptr);

}  // namespace arcsweep
