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
