#include "reference.hpp"

#include <mpfr.h>

#include <cmath>
#include <stdexcept>

namespace ref {

mpz_class scaled(double x) {
  if (x == 0) return 0;
  int e = 0;
  const double m = std::frexp(x, &e);          // x = m 2^e, 0.5 <= |m| < 1
  const long mant = static_cast<long>(std::ldexp(m, 53));  // exact: 53-bit integer
  mpz_class z = mant;
  const long shift = static_cast<long>(e) - 53 + 1074;
  if (shift >= 0) {
    mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
  } else {  // subnormal: the low bits of mant are zero, the division is exact
    mpz_tdiv_q_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(-shift));
  }
  return z;
}

int orient(arcsweep::Point a, arcsweep::Point b, arcsweep::Point c) {
  const mpz_class ax = scaled(a.x), ay = scaled(a.y), bx = scaled(b.x), by = scaled(b.y);
  const mpz_class cx = scaled(c.x), cy = scaled(c.y);
  const mpz_class d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return sgn(d);
}

namespace {

// a + b sqrt(c) == 0, for any c >= 0 (square or not).
bool is_zero_one(const mpq_class& a, const mpq_class& b, const mpq_class& c) {
  if (sgn(b) == 0 || sgn(c) == 0) return sgn(a) == 0;
  if (a * a != b * b * c) return false;
  return sgn(a) == 0 || sgn(a) == -sgn(b);
}

struct Bounds {
  mpfr_t lo, hi;
  explicit Bounds(mpfr_prec_t p) { mpfr_inits2(p, lo, hi, static_cast<mpfr_ptr>(nullptr)); }
  ~Bounds() { mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr)); }
};

// Enclose b * sqrt(c) at precision p into out (added to out).
void add_root_term(Bounds& out, const mpq_class& b, const mpq_class& c, mpfr_prec_t p) {
  if (sgn(b) == 0 || sgn(c) == 0) return;
  Bounds s(p), bb(p), t(p);
  mpfr_set_q(s.lo, c.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(s.hi, c.get_mpq_t(), MPFR_RNDU);
  mpfr_sqrt(s.lo, s.lo, MPFR_RNDD);
  mpfr_sqrt(s.hi, s.hi, MPFR_RNDU);
  mpfr_set_q(bb.lo, b.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(bb.hi, b.get_mpq_t(), MPFR_RNDU);
  if (sgn(b) > 0) {
    mpfr_mul(t.lo, bb.lo, s.lo, MPFR_RNDD);
    mpfr_mul(t.hi, bb.hi, s.hi, MPFR_RNDU);
  } else {
    mpfr_mul(t.lo, bb.lo, s.hi, MPFR_RNDD);
    mpfr_mul(t.hi, bb.hi, s.lo, MPFR_RNDU);
  }
  mpfr_add(out.lo, out.lo, t.lo, MPFR_RNDD);
  mpfr_add(out.hi, out.hi, t.hi, MPFR_RNDU);
}

}  // namespace

int sign_sum(const mpq_class& a, const mpq_class& b, const mpq_class& c, const mpq_class& d,
             const mpq_class& e) {
  if (sgn(c) < 0 || sgn(e) < 0) throw std::invalid_argument("negative radicand");
  // Exact zero test. X = a + b sqrt(c), Y = d sqrt(e): X + Y = 0 iff X^2 = Y^2 and X, Y do not have
  // the same non-zero sign.
  bool zero;
  if (sgn(d) == 0 || sgn(e) == 0) {
    zero = is_zero_one(a, b, c);
  } else if (sgn(b) == 0 || sgn(c) == 0) {
    zero = is_zero_one(a, d, e);
  } else {
    const bool squares_equal = is_zero_one(a * a + b * b * c - d * d * e, 2 * a * b, c);
    zero = squares_equal && sign_sum(a, b, c) != sgn(d);
  }
  if (zero) return 0;
  for (mpfr_prec_t p = 64; p <= (1 << 20); p *= 2) {
    Bounds v(p);
    mpfr_set_q(v.lo, a.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(v.hi, a.get_mpq_t(), MPFR_RNDU);
    add_root_term(v, b, c, p);
    add_root_term(v, d, e, p);
    if (mpfr_sgn(v.lo) > 0) return 1;
    if (mpfr_sgn(v.hi) < 0) return -1;
  }
  throw std::runtime_error("reference: precision exhausted");
}

int compare_roots(const mpq_class& ax, const mpq_class& bx, const mpq_class& cx, const mpq_class& ay,
                  const mpq_class& by, const mpq_class& cy) {
  return sign_sum(ax - ay, bx, cx, -by, cy);
}

int power(const RPoint& p, const mpq_class& cx, const mpq_class& cy, const mpq_class& r2) {
  // (u + v s)^2 = u^2 + v^2 c + 2uv s with s = sqrt(c).
  const mpq_class ux = p.ax - cx, uy = p.ay - cy;
  const mpq_class rational = ux * ux + p.bx * p.bx * p.c + uy * uy + p.by * p.by * p.c - r2;
  const mpq_class irr = 2 * (ux * p.bx + uy * p.by);
  return sign_sum(rational, irr, p.c);
}

int orient(arcsweep::Point a, arcsweep::Point b, const RPoint& p) {
  const mpq_class ax(a.x), ay(a.y), bx(b.x), by(b.y);
  const mpq_class rational = (bx - ax) * (p.ay - ay) - (by - ay) * (p.ax - ax);
  const mpq_class irr = (bx - ax) * p.by - (by - ay) * p.bx;
  return sign_sum(rational, irr, p.c);
}

}  // namespace ref
