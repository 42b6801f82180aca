#include <arcsweep/kernel/rational.hpp>

#include <cmath>
#include <limits>

namespace arcsweep {

Interval enclose(const Rational& q) {
  const double d = q.get_d();  // truncation towards zero (GMP documents this)
  if (std::isfinite(d) && cmp(q, Rational(d)) == 0) return Interval(d);
  const double inf = std::numeric_limits<double>::infinity();
  return Interval(std::nextafter(d, -inf), std::nextafter(d, inf));
}

dw::Num to_double_word(const Rational& q) {
  // hi and lo truncated (as enclose()): |q - hi| < ulp(hi) <= 2^-52 |hi|, and lo, truncated from the
  // exact q - hi, is within ulp(lo) <= 2^-104 |hi| of it (or, in the subnormals, within 2^-1074:
  // kAbs covers both). two_sum normalises the pair exactly.
  const double hi = q.get_d();
  if (!std::isfinite(hi)) return {hi, 0, std::numeric_limits<double>::infinity()};
  const double lo = Rational(q - Rational(hi)).get_d();
  dw::Num z;
  dw::detail::two_sum(hi, lo, z.hi, z.lo);
  z.err = std::ldexp(std::fabs(hi), -102) * dw::detail::kGrow + dw::detail::kAbs;
  return z;
}

bool is_square(const Rational& q, Rational* root) {
  if (sgn(q) < 0) return false;
  // mpq_class is canonical (lowest terms, positive denominator), so q is a square exactly when
  // numerator and denominator are.
  if (!mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t())) return false;
  if (root) {
    mpz_class n, d;
    mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
    mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
    *root = Rational(n, d);
    root->canonicalize();
  }
  return true;
}

}  // namespace arcsweep
